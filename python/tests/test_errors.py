"""Every class of bad input raises its typed exception, naming what is wrong."""

import math

import numpy as np
import pytest

import faultline
from conftest import PANDA_Q


def test_hierarchy():
    for cls in (
        faultline.RobotFileError,
        faultline.MeshError,
        faultline.InvalidInputError,
        faultline.UnreachableError,
        faultline.SingularError,
        faultline.NumericalError,
        faultline.MapError,
    ):
        assert issubclass(cls, faultline.FaultlineError)
    assert issubclass(faultline.InvalidInputError, ValueError)
    assert issubclass(faultline.NumericalError, ArithmeticError)
    assert faultline.FaultlineError.__module__ == "faultline"


def test_missing_file():
    with pytest.raises(faultline.RobotFileError, match="nonexistent.urdf"):
        faultline.Robot.load("/nonexistent.urdf")


def test_malformed_urdf(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'></robot>")
    with pytest.raises(faultline.RobotFileError, match="bad.urdf"):
        faultline.Robot.load(bad)


def test_unknown_tip(tmp_path):
    from conftest import PANDA

    with pytest.raises(faultline.RobotFileError, match="no_such_link"):
        faultline.Robot.load(PANDA, tip="no_such_link")


def test_missing_mesh(tmp_path):
    urdf = tmp_path / "r.urdf"
    urdf.write_text(
        """<robot name="r">
  <link name="a"/>
  <link name="b"><collision><geometry><mesh filename="missing.stl"/></geometry></collision></link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>"""
    )
    robot = faultline.Robot.load(urdf)
    with pytest.raises(faultline.MeshError, match="missing.stl"):
        robot.moments()


@pytest.mark.parametrize(
    "q, match",
    [([0.0] * 6, "6 values"), ([math.nan] * 7, "not finite"), ("no_such_configuration", "no_such_configuration")],
)
def test_bad_configuration(panda, q, match):
    with pytest.raises(faultline.InvalidInputError, match=match):
        panda.measure(q, failure="free-swinging")


def test_bad_arguments(panda):
    with pytest.raises(faultline.InvalidInputError, match="bogus"):
        panda.measure(PANDA_Q, failure="bogus")
    with pytest.raises(faultline.InvalidInputError, match="wobbly"):
        panda.measure(PANDA_Q, failure="free-swinging", phi="wobbly")
    with pytest.raises(faultline.InvalidInputError, match="links are 1..=7"):
        panda.measure(PANDA_Q, failure="free-swinging", link=9)
    with pytest.raises(faultline.InvalidInputError, match="joints are 1..=7"):
        panda.settle(PANDA_Q, 8)
    with pytest.raises(faultline.InvalidInputError, match="rotation"):
        panda.ik([0.4, 0, 0.5], rotation=np.ones((3, 3)))
    with pytest.raises(faultline.InvalidInputError):
        panda.measure(np.zeros((7, 7)), failure="free-swinging")
    with pytest.raises(faultline.InvalidInputError, match="direction"):
        panda.optimize(PANDA_Q, failure="free-swinging", direction="sideways")


def test_unreachable(panda):
    with pytest.raises(faultline.UnreachableError, match="residual"):
        panda.ik([5.0, 5.0, 5.0], rpy=[0, 0, 0], restarts=3)


def test_no_redundancy(k1207i):
    # a pose task on 6 joints of a 7-joint arm leaves one; a position-only arm of 3 joints
    # with a 6-row pose task has none
    from conftest import PLANAR3

    planar = faultline.Robot.load(PLANAR3)
    with pytest.raises(faultline.InvalidInputError, match="redundancy"):
        planar.optimize([0.1, 0.2, 0.3], failure="calibration:0.1", task="pose")
