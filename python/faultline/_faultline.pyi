"""Type stubs of the extension module (re-exported by `faultline`).

Units SI (m, rad, kg); every vector in the robot's base frame; joints 1..n in messages,
0..n-1 in arrays; link k's entries at [k] with the base at [0]. Equation numbers are
English & Maciejewski (2000)'s.
"""

from os import PathLike
from typing import Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Array = npt.NDArray[np.float64]
ArrayLike = Union[Sequence[float], npt.NDArray[np.floating]]
Configuration = Union[str, ArrayLike]
"""A configuration: a name (`home`, `zeros`, a named one of the robot file) or n values."""

class FaultlineError(Exception):
    """Every error faultline raises derives from this."""

class RobotFileError(FaultlineError):
    """A robot file (URDF or D-H TOML) that cannot be read, parsed or made into a chain."""

class MeshError(FaultlineError):
    """A link's geometry (mesh file, primitive, inertial) that gives no valid moments."""

class InvalidInputError(FaultlineError, ValueError):
    """A bad argument: q, a failure spec, an option."""

class UnreachableError(FaultlineError):
    """No configuration inside the joint limits reaches the asked tool pose."""

class SingularError(FaultlineError):
    """A singular Jacobian or a self-motion that cannot be traced through a singularity."""

class NumericalError(FaultlineError, ArithmeticError):
    """A result that is NaN or infinite."""

class MapError(FaultlineError):
    """A workspace map request (grid, shard, map file) that cannot be carried out."""

class Frames:
    """Forward kinematics at q (base frame; m, rad)."""

    q: Array
    """The configuration (n,)."""
    axis_points: Array
    """A point on each joint axis (n×3, m)."""
    axis_directions: Array
    """Each joint axis's unit direction (n×3)."""
    link_poses: Array
    """Each link frame as a 4×4 homogeneous matrix ((n+1)×4×4, the base at [0])."""
    tool_pose: Array
    """The tool frame (4×4)."""
    jacobian: Array
    """The tool Jacobian (6×n): linear (m/s) then angular (rad/s) rows per q̇."""

class Moments:
    """Each link's interest object's moments in its own link frame (eqs. 13–15), base at [0]."""

    mass: Array
    """m = ∫ρ dω ((n+1,); kg for the inertial weighting)."""
    first: Array
    """h = ∫ρ r dω ((n+1)×3)."""
    inertia: Array
    """I = ∫ρ(‖r‖²E − r rᵀ) dω about the frame origin ((n+1)×3×3)."""
    weighting: str
    notes: List[str]

class Settle:
    """Where a free-swinging joint comes to rest (Sec. IV-C)."""

    joint: int
    joint_error: float
    """q̃_i, rad or m."""
    gradient: Array
    """∇q̃_i (n,)."""
    hit_stop: bool
    neutral: bool
    status: str
    settled_q: Array

class IkSolution:
    q: Array
    position_residual: float
    orientation_residual: float
    iterations: int

class Optimum:
    """The outcome of `Robot.optimize` (the fields of `faultline optimize --json`)."""

    direction: str
    method: str
    task: str
    start_q: Array
    q: Array
    start_cost: float
    cost: float
    task_error: float
    projected_gradient_norm: float
    iterations: int
    stop: str
    active_limits: List[int]
    extended_outcome: Optional[str]

class LoopPoint:
    q: Array
    cost: float
    loop_index: int
    at_limit: bool
    arc: float

class Loop:
    closed: bool
    length: float
    feasible_fraction: float
    points: Array
    """The traced configurations (m×n)."""
    arc_positions: Array
    arcs: Array
    """Arcs inside the limits as [start, end] arc-length positions (k×2)."""
    winding: List[int]

class SelfMotion:
    """The outcome of `Robot.self_motion` (the fields of `faultline self-motion --json`)."""

    loops: List[Loop]
    worst: Optional[LoopPoint]
    best: Optional[LoopPoint]
    local_minima: List[LoopPoint]
    local_maxima: List[LoopPoint]
    start_cost: float

class View:
    """A self-contained 3-D page of a robot's failures (three.js embedded, no network): the
    page of `faultline view`, shown inline in Jupyter and written by `save`."""

    @property
    def html(self) -> str:
        """The page's HTML."""
    @property
    def scene_json(self) -> str:
        """The scene embedded in the page as JSON text (robot, q, joints with axis_point,
        axis_direction, measure, q_error; links, meshes, self_motion)."""
    def save(self, path: Union[str, PathLike[str]]) -> None:
        """Writes the page (HTML) to `path`."""
    def _repr_html_(self) -> str:
        """An `<iframe srcdoc=...>` holding the page, for Jupyter."""

class Map:
    """A workspace map: per grid position (one tool orientation) reachability and the best
    and worst failure cost over every configuration reaching it, with those configurations."""

    @property
    def columns(self) -> Dict[str, Union[Array, npt.NDArray[np.int64], npt.NDArray[np.bool_], List[str], List[Optional[str]]]]:
        """index, ix, iy, iz, x, y, z (m), reachable, method, loops, best, worst (NaN where
        none), best_q, worst_q (rows×n), error."""
    @property
    def meta(self) -> List[Tuple[str, str]]: ...
    def __len__(self) -> int: ...
    def __eq__(self, other: object) -> bool: ...
    def write(self, path: Union[str, PathLike[str]]) -> None: ...
    def to_csv(self) -> str: ...
    @staticmethod
    def from_csv(text: str) -> Map: ...

def read_map(path: Union[str, PathLike[str]]) -> Map: ...
def merge_maps(shards: Sequence[Map]) -> Map: ...
def grid_size(grid: str) -> int: ...

class Robot:
    """A serial chain from a URDF or D-H robot file, with gravity and named configurations."""

    @staticmethod
    def load(
        path: Union[str, PathLike[str]],
        *,
        tip: Optional[str] = None,
        base: Optional[str] = None,
        package_paths: Sequence[Union[str, PathLike[str]]] = (),
    ) -> Robot: ...
    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def joint_names(self) -> List[str]: ...
    @property
    def joint_kinds(self) -> List[str]: ...
    @property
    def link_names(self) -> List[str]: ...
    @property
    def lower(self) -> Array: ...
    @property
    def upper(self) -> Array: ...
    @property
    def gravity(self) -> Array: ...
    @property
    def configurations(self) -> Dict[str, Array]: ...
    @property
    def source(self) -> str: ...
    @property
    def notes(self) -> List[str]: ...
    def configuration(self, q: Configuration) -> Array: ...
    def frames(self, q: Configuration) -> Frames: ...
    def moments(self, weighting: str = "geometry", *, mesh_policy: str = "hull") -> Moments: ...
    def joint_errors(self, q: Configuration, failure: str) -> Tuple[Array, Array, List[str]]:
        """(q̃ (n,), ∇q̃ (n×n), statuses) of a failure model (Sec. IV)."""
    def measure(
        self,
        q: Configuration,
        *,
        failure: str,
        phi: str = "euclidean",
        weighting: str = "geometry",
        link: Optional[int] = None,
        mesh_policy: str = "hull",
    ) -> Tuple[Array, Array]:
        """(values (n,), gradient (n×n)): δ̂_i (eq. 26) or o_i(Ω_K) (eq. 21), ∂/∂q (eqs. 29–34)."""
    def settle(self, q: Configuration, joint: int) -> Settle: ...
    def ik(
        self,
        xyz: ArrayLike,
        *,
        rpy: Optional[ArrayLike] = None,
        rotation: Optional[ArrayLike] = None,
        position_only: bool = False,
        start: Optional[Configuration] = None,
        restarts: int = 100,
        seed: int = 1,
    ) -> IkSolution: ...
    def optimize(
        self,
        q: Configuration,
        *,
        failure: str,
        direction: str = "best",
        phi: str = "euclidean",
        weighting: str = "geometry",
        link: Optional[int] = None,
        joint: Optional[int] = None,
        task: str = "pose",
        xyz: Optional[ArrayLike] = None,
        rpy: Optional[ArrayLike] = None,
        rotation: Optional[ArrayLike] = None,
        method: str = "gradient-projection",
        mesh_policy: str = "hull",
    ) -> Optimum:
        """Gradient projection (eq. 35), optionally polished by the extended Jacobian."""
    def self_motion(
        self,
        q: Configuration,
        *,
        failure: str,
        phi: str = "euclidean",
        weighting: str = "geometry",
        link: Optional[int] = None,
        joint: Optional[int] = None,
        task: str = "pose",
        xyz: Optional[ArrayLike] = None,
        rpy: Optional[ArrayLike] = None,
        rotation: Optional[ArrayLike] = None,
        all_loops: bool = False,
        mesh_policy: str = "hull",
    ) -> SelfMotion: ...
    def view(
        self,
        q: Configuration,
        *,
        failure: str,
        phi: str = "euclidean",
        weighting: str = "geometry",
        link: Optional[int] = None,
        mesh_policy: str = "hull",
        self_motion: bool = False,
        all_loops: bool = False,
        joint: Optional[int] = None,
        task: str = "pose",
        xyz: Optional[ArrayLike] = None,
        rpy: Optional[ArrayLike] = None,
        rotation: Optional[ArrayLike] = None,
    ) -> View:
        """The 3-D page of `faultline view` at q: the arm, each joint's failure, the links'
        shares of its measure and, with `self_motion=True`, the self-motion loops."""
    def map(
        self,
        grid: str,
        *,
        failure: str,
        rpy: Optional[ArrayLike] = None,
        rotation: Optional[ArrayLike] = None,
        phi: str = "euclidean",
        weighting: str = "geometry",
        link: Optional[int] = None,
        joint: Optional[int] = None,
        task: str = "pose",
        shard: str = "1/1",
        starts: int = 16,
        ik_restarts: int = 4,
        seed: int = 1,
        threads: Optional[int] = None,
        mesh_policy: str = "hull",
    ) -> Map:
        """The workspace map over grid "X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ" (m, base frame)."""
