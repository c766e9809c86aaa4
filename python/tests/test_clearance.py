"""Robot.clearance against `faultline clearance --json` on the same inputs (issue 31)."""

import pytest

from conftest import PANDA, REPO, close

SCENE = str(REPO / "fixtures/scenes/panda-cell.toml")


@pytest.mark.parametrize("failure", ["calibration:0.5", "free-swinging"])
@pytest.mark.parametrize("hull", [False, True])
def test_clearance_matches_the_cli(cli, panda, failure, hull):
    extra = ["--hull"] if hull else []
    ref = cli("clearance", "--robot", PANDA, "--tip", "panda_hand", "--q", "home", "--failure", failure, "--scene", SCENE, *extra)
    got = panda.clearance("home", failure=failure, scene=SCENE, hull=hull)
    assert len(got) == len(ref["joints"]) == 7
    for g, r in zip(got, ref["joints"]):
        for key in ["joint", "contact", "link", "obstacle", "outcome", "direction"]:
            assert g[key] == r[key], key
        for key in ["q_error", "start_clearance", "min_clearance", "at_fraction", "first_contact_fraction"]:
            if r[key] is None:
                assert g[key] is None, key
            else:
                close(g[key], r[key])


def test_one_joint_and_bad_scene(panda, tmp_path):
    hit = panda.clearance("home", failure="calibration:0.5", scene=SCENE, joint=2)
    assert [h["joint"] for h in hit] == [2] and hit[0]["contact"] and hit[0]["obstacle"] == "wall"
    bad = tmp_path / "bad.toml"
    bad.write_text('[[obstacle]]\nname = "t"\nshape = "box"\n')
    with pytest.raises(ValueError, match="obstacle 't': missing 'size'"):
        panda.clearance("home", failure="calibration:0.1", scene=str(bad))
