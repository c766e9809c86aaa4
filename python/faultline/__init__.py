"""faultline: how far each part of a manipulator moves if one joint fails, and how to
keep that motion small with the arm's spare degrees of freedom.

Implements English & Maciejewski, "Measuring and Reducing the Euclidean-Space Effects of
Robotic Joint Failures" (IEEE Trans. Robotics and Automation, 2000); equation numbers in
the docstrings are the paper's. Units SI (m, rad, kg); every vector in the robot's base
frame; joints are 1..n in messages and 0..n-1 in arrays.

    >>> import faultline
    >>> robot = faultline.Robot.load(
    ...     "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf",
    ...     tip="panda_hand")                              # paths from the repository root
    >>> values, gradient = robot.measure("home", failure="free-swinging")
    >>> values.shape, gradient.shape                   # δ̂_i (eq. 26) and ∂δ̂_i/∂q_j
    ((7,), (7, 7))

`Robot` does the per-configuration work (frames, moments, joint errors, the measures and
their gradients, settle, IK, optimize, self-motion) and workspace maps (`Robot.map`,
`Map`, `read_map`, `merge_maps`); `faultline.distributed` runs a map on a Dask cluster.
"""

from ._faultline import (  # noqa: F401
    FaultlineError,
    Map,
    Frames,
    IkSolution,
    InvalidInputError,
    Loop,
    LoopPoint,
    MapError,
    MeshError,
    Moments,
    NumericalError,
    Optimum,
    Robot,
    RobotFileError,
    SelfMotion,
    Settle,
    SingularError,
    UnreachableError,
    View,
    __version__,
    grid_size,
    merge_maps,
    read_map,
)
__all__ = [name for name in dir() if not name.startswith("_")]
