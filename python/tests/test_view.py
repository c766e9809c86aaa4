"""`Robot.view` against `faultline view`: the page the binding saves embeds the same scene
as the page the CLI writes (every number, 1e-12), and shows inline as an iframe."""

import html
import json
import subprocess

import pytest

from conftest import PANDA, PLANAR3, REPO, close, qtext

SCENE_OPEN = '<script type="application/json" id="faultline-scene">'


def embedded(page):
    start = page.index(SCENE_OPEN) + len(SCENE_OPEN)
    return json.loads(page[start : page.index("</script>", start)])


def same(a, b, path="scene"):
    """Equal JSON values, floats to 1e-12 of the larger."""
    if isinstance(a, dict):
        assert sorted(a) == sorted(b), path
        for k in a:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= 1e-12 * max(1.0, abs(a), abs(b)), f"{path}: {a} vs {b}"
    else:
        assert a == b, f"{path}: {a!r} vs {b!r}"


CASES = {
    "panda-self-motion": (
        PANDA,
        ["--tip", "panda_hand"],
        [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8],
        {"failure": "calibration:0.1", "self_motion": True},
        ["--failure", "calibration:0.1", "--self-motion"],
    ),
    "planar3-link": (
        PLANAR3,
        [],
        [-0.9, -1.0, 1.7],
        {"failure": "locked:2=0.3", "phi": "path-length", "link": 3},
        ["--failure", "locked:2=0.3", "--phi", "path-length", "--link", "3"],
    ),
}


@pytest.mark.parametrize("name", list(CASES))
def test_saved_view_embeds_the_clis_scene(tmp_path, cli_binary, panda, planar3, name):
    path, extra, q, kwargs, flags = CASES[name]
    robot = panda if path == PANDA else planar3
    view = robot.view(q, **kwargs)
    saved = tmp_path / "python.html"
    view.save(saved)
    page = saved.read_text()
    assert page == view.html
    out = tmp_path / "cli.html"
    subprocess.run(
        [cli_binary, "view", "--robot", str(path), *extra, "--q", qtext(q), *flags, "--out", str(out)],
        check=True,
        capture_output=True,
    )
    ours, theirs = embedded(page), embedded(out.read_text())
    same(ours, theirs)
    assert json.loads(view.scene_json) == ours
    measures = [j["measure"] for j in ours["joints"]]
    close(measures, [j["measure"] for j in theirs["joints"]])


def test_view_shows_inline_as_an_iframe(planar3):
    view = planar3.view([-0.9, -1.0, 1.7], failure="calibration:0.1")
    shown = view._repr_html_()
    assert shown.startswith('<iframe srcdoc="') and "</iframe>" in shown
    srcdoc = shown[len('<iframe srcdoc="') : shown.index('"', len('<iframe srcdoc="'))]
    assert html.unescape(srcdoc) == view.html  # the whole page, escaped, nothing else
    assert "View(" in repr(view)


def test_view_with_a_scene_embeds_the_clearances_robot_clearance_gives(panda):
    """Two routes through the bindings: the view's embedded obstacles and per-joint
    clearances against `robot.clearance` and the scene file's names (1e-12)."""
    scene = str(REPO / "fixtures/scenes/panda-cell.toml")
    q = "home"
    v = panda.view(q, failure="calibration:0.5", scene=scene)
    s = json.loads(v.scene_json)
    assert [o["name"] for o in s["obstacles"]] == ["table", "wall", "bin", "lamp"]
    direct = panda.clearance(q, failure="calibration:0.5", scene=scene)
    for joint, c in zip(s["joints"], direct):
        for key in ("start_clearance", "min_clearance", "at_fraction", "first_contact_fraction"):
            same(joint["clearance"][key], c[key], f"joint {c['joint']}.{key}")
        assert (joint["clearance"]["contact"], joint["clearance"]["obstacle"]) == (c["contact"], c["obstacle"])
    assert any(c["contact"] for c in direct), "the wall is reached at home under a 0.5 rad bound"
    # without a scene: no obstacles, no clearances
    bare = json.loads(panda.view(q, failure="calibration:0.5").scene_json)
    assert bare["obstacles"] == [] and all(j["clearance"] is None for j in bare["joints"])
