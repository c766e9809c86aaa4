"""Every binding against `faultline ... --json` on the same inputs (1e-12 of the largest entry).

The CLI is a separate program over the same library crates: the oracle for the binding
layer (argument parsing, defaults, array layout, units).
"""

import numpy as np
import pytest

from conftest import K1207I, PANDA, PANDA_Q, PLANAR3, close, qtext

ROBOTS = {
    "panda": (PANDA, ["--tip", "panda_hand"], PANDA_Q),
    "k1207i": (K1207I, [], [0.3, -0.4, 0.5, 1.2, -0.7, 0.9, 0.2]),
    "planar3": (PLANAR3, [], [-0.9, -1.0, 1.7]),
}


def robot_args(name):
    path, extra, q = ROBOTS[name]
    return ["--robot", path, *extra], q


@pytest.fixture(scope="module")
def robots(panda, k1207i, planar3):
    return {"panda": panda, "k1207i": k1207i, "planar3": planar3}


@pytest.mark.parametrize("name", list(ROBOTS))
def test_frames(cli, robots, name):
    args, q = robot_args(name)
    ref = cli("frames", *args, "--q", qtext(q))
    f = robots[name].frames(q)
    close(f.axis_points, [j["axis_point"] for j in ref["joints"]])
    close(f.axis_directions, [j["axis_direction"] for j in ref["joints"]])
    close(f.link_poses[1:, :3, 3], [link["position"] for link in ref["links"]])
    close(f.link_poses[1:, :3, :3], [link["rotation"] for link in ref["links"]])
    close(f.jacobian, ref["jacobian"])
    # a homogeneous matrix: last row (0, 0, 0, 1), orthonormal rotation
    close(f.link_poses[:, 3, :], np.tile([0.0, 0.0, 0.0, 1.0], (len(f.link_poses), 1)))
    for pose in f.link_poses:
        close(pose[:3, :3] @ pose[:3, :3].T, np.eye(3), rel=1e-14)


@pytest.mark.parametrize("name", ["panda", "k1207i"])
@pytest.mark.parametrize("weighting", ["geometry", "inertial"])
def test_moments(cli, robots, name, weighting):
    args, _ = robot_args(name)
    ref = cli("moments", *args, "--weighting", weighting)
    m = robots[name].moments(weighting)
    links = ref["links"]
    assert len(m.mass) == len(links) + 1  # the base's object at [0]
    close(m.mass[1:], [link["m"] for link in links])
    close(m.first[1:], [link["h"] for link in links])
    close(m.inertia[1:], [link["I"] for link in links])


FAILURES = ["free-swinging", "calibration:0.1", "locked:2=0.3,5=-0.2", "free-swinging:4"]


@pytest.mark.parametrize("name", list(ROBOTS))
@pytest.mark.parametrize("failure", FAILURES)
@pytest.mark.parametrize("phi", ["euclidean", "path-length"])
def test_measure(cli, robots, name, failure, phi):
    args, q = robot_args(name)
    if name == "planar3":  # three joints
        failure = {"locked:2=0.3,5=-0.2": "locked:2=0.3", "free-swinging:4": "free-swinging:2"}.get(failure, failure)
    ref = cli("measure", *args, "--q", qtext(q), "--failure", failure, "--phi", phi)
    values, gradient = robots[name].measure(q, failure=failure, phi=phi)
    close(values, [j["measure"] for j in ref["joints"]])
    close(gradient, [j["gradient"] for j in ref["joints"]])
    errors, errors_gradient, status = robots[name].joint_errors(q, failure)
    close(errors, [j["joint_error"] for j in ref["joints"]])
    assert status == [j["status"] for j in ref["joints"]]
    assert errors_gradient.shape == (len(q), len(q))


@pytest.mark.parametrize("link", [3, 7])
def test_measure_one_link(cli, panda, link):
    args, q = robot_args("panda")
    ref = cli("measure", *args, "--q", qtext(q), "--failure", "free-swinging", "--link", link, "--weighting", "inertial")
    values, gradient = panda.measure(q, failure="free-swinging", link=link, weighting="inertial")
    close(values, [j["measure"] for j in ref["joints"]])
    close(gradient, [j["gradient"] for j in ref["joints"]])


@pytest.mark.parametrize("joint", range(1, 8))
def test_settle(cli, panda, joint):
    args, q = robot_args("panda")
    ref = cli("settle", *args, "--q", qtext(q), "--joint", joint)
    s = panda.settle(q, joint)
    close([s.joint_error], [ref["joint_error"]])
    close(s.gradient, ref["gradient"])
    close(s.settled_q, ref["settled_q"])
    assert (s.hit_stop, s.neutral) == (ref["hit_stop"], ref["neutral"])


def test_ik(cli, panda):
    args, _ = robot_args("panda")
    ref = cli("ik", *args, "--xyz", "0.4,0.1,0.5", "--rpy", "3.14159,0,0")
    sol = panda.ik([0.4, 0.1, 0.5], rpy=[3.14159, 0, 0])
    close(sol.q, ref["q"])
    assert sol.iterations == ref["iterations"]
    # and it reaches the pose (FK as the oracle)
    close(panda.frames(sol.q).tool_pose[:3, 3], [0.4, 0.1, 0.5], rel=1e-9)


@pytest.mark.parametrize("direction", ["best", "worst"])
@pytest.mark.parametrize("method", ["gradient-projection", "extended-jacobian"])
def test_optimize(cli, panda, direction, method):
    args, q = robot_args("panda")
    ref = cli("optimize", *args, "--q", qtext(q), "--failure", "free-swinging", f"--{direction}", "--method", method)
    o = panda.optimize(q, failure="free-swinging", direction=direction, method=method)
    close(o.q, ref["q"])
    close([o.cost, o.start_cost, o.task_error], [ref["cost"], ref["start_cost"], ref["task_error"]])
    assert (o.iterations, o.stop, o.active_limits) == (ref["iterations"], ref["stop"], ref["active_limits"])
    assert o.extended_outcome == ref["extended_outcome"]
    close(o.history, ref["history"])
    assert o.history[0] == o.start_cost and o.history[-1] == o.cost
    # the cost reported is the measure's sum at q
    values, _ = panda.measure(o.q, failure="free-swinging")
    close([values.sum()], [o.cost])


def test_optimize_planar_plane_task(cli, planar3):
    args, q = robot_args("planar3")
    ref = cli("optimize", *args, "--q", qtext(q), "--failure", "calibration:0.1", "--best", "--task", "plane")
    o = planar3.optimize(q, failure="calibration:0.1", task="plane")
    close(o.q, ref["q"])
    close([o.cost], [ref["cost"]])


@pytest.mark.parametrize("all_loops", [False, True])
def test_self_motion(cli, panda, all_loops):
    args, q = robot_args("panda")
    extra = ["--all-loops"] if all_loops else []
    ref = cli("self-motion", *args, "--q", qtext(q), "--failure", "free-swinging", *extra)
    s = panda.self_motion(q, failure="free-swinging", all_loops=all_loops)
    assert len(s.loops) == len(ref["loops"])
    for mine, theirs in zip(s.loops, ref["loops"]):
        assert mine.closed == theirs["closed"] and len(mine.points) == theirs["points"]
        close([mine.length, mine.feasible_fraction], [theirs["length"], theirs["feasible_fraction"]])
        close(mine.arcs, np.asarray(theirs["arcs"]).reshape(-1, 2))
        assert mine.winding == theirs["winding"]
    for key in ("best", "worst"):
        close(getattr(s, key).q, ref[key]["q"])
        close([getattr(s, key).cost], [ref[key]["cost"]])
    close([p.cost for p in s.local_minima], [p["cost"] for p in ref["local_minima"]])
    close([s.start_cost], [ref["start_cost"]])
    # every loop point keeps the tool where q puts it (FK as the oracle)
    tool = panda.frames(q).tool_pose
    for p in s.loops[0].points[::20]:
        close(panda.frames(p).tool_pose, tool, rel=1e-8)


def test_explicit_target_matches_cli(cli, panda):
    args, q = robot_args("panda")
    ref = cli(
        "optimize", *args, "--q", qtext(q), "--failure", "calibration:0.05", "--best",
        "--xyz", "0.35,0.05,0.55", "--rpy", "3.14159,0,0",
    )
    o = panda.optimize(q, failure="calibration:0.05", xyz=[0.35, 0.05, 0.55], rpy=[3.14159, 0, 0])
    close(o.q, ref["q"])
    close(panda.frames(o.q).tool_pose[:3, 3], [0.35, 0.05, 0.55], rel=1e-8)
