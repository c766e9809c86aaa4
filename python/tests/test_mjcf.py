"""MJCF and xacro robots through `faultline.Robot.load` (issue 30): the bindings against the
command line on an MJCF arm, keyframes and gravity from the file, and xacro's typed errors."""

import numpy as np
import pytest

import faultline
from conftest import REPO

XARM7 = REPO / "fixtures/robots/robosuite-xarm7/robot.xml"
PRIMITIVES = REPO / "fixtures/robots/mjcf-tests/primitives.xml"
XACRO = REPO / "fixtures/robots/xacro-tests/arm.urdf.xacro"


def test_mjcf_measure_matches_the_cli(cli):
    q = [0.0, -0.3, 0.0, 0.8, 0.0, 1.1, 0.0]
    robot = faultline.Robot.load(XARM7)
    assert robot.dof == 7 and robot.link_names[-1] == "link7"
    ref = cli("measure", "--robot", XARM7, "--q", ",".join(map(str, q)), "--failure", "free-swinging",
              "--phi", "path-length", "--weighting", "inertial")
    values, gradient = robot.measure(q, failure="free-swinging", phi="path-length", weighting="inertial")
    np.testing.assert_allclose(values, [j["measure"] for j in ref["joints"]], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(gradient, [j["gradient"] for j in ref["joints"]], rtol=1e-12, atol=1e-15)


def test_mjcf_keyframe_and_gravity():
    robot = faultline.Robot.load(PRIMITIVES, tip="tool")
    assert robot.configurations["home"].tolist() == [0.1, 0.2, 0.05, -0.3]
    assert robot.gravity.tolist() == [0.0, 0.0, -9.5]


def test_mjcf_errors_are_robot_file_errors():
    with pytest.raises(faultline.RobotFileError, match="two-tips.xml.*left, right"):
        faultline.Robot.load(REPO / "tests/bad-input/mjcf-two-tips.xml")


def test_xacro_without_its_command_names_pip_install(monkeypatch):
    monkeypatch.setenv("FAULTLINE_XACRO", "/nonexistent/xacro-command")
    with pytest.raises(faultline.RobotFileError, match="pip install xacro"):
        faultline.Robot.load(XACRO, xacro_args=["upper_length=0.55"])
