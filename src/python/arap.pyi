"""As-Rigid-As-Possible surface deformation (Sorkine & Alexa 2007): the solver, mesh files and scenes of libarap."""

import os
from typing import Any, Optional, Sequence, Tuple, overload

import numpy as np
import numpy.typing as npt

__version__: str
build_commit: str

class InputError(ValueError):
    """A file, an argument or a constraint the library refuses; the message names the file and the place."""

class OutputError(OSError):
    """A file that could not be written (nothing half-written is left)."""

class NumericalError(ArithmeticError):
    """A factorization or an iteration that failed (a degenerate mesh, weights that are not positive definite)."""

class Constraints:
    """A constraint set: fixed vertices, handle groups and a region."""
    @property
    def fixed(self) -> list[int]: ...
    @property
    def handles(self) -> list[list[int]]: ...
    @property
    def region(self) -> Optional[list[int]]: ...

class Mesh:
    """A mesh file as read: positions, triangles, and everything else it holds."""
    @property
    def positions(self) -> npt.NDArray[np.float64]: ...
    @property
    def triangles(self) -> npt.NDArray[np.int32]: ...
    @property
    def face_count(self) -> int: ...
    @property
    def source(self) -> os.PathLike[str]: ...

class Scene:
    """A scene file: the mesh it names, its constraints and the solver settings it overrides."""
    @property
    def mesh(self) -> Optional[os.PathLike[str]]: ...
    @property
    def constraints(self) -> Constraints: ...
    @property
    def baked_count(self) -> int: ...
    @property
    def solver(self) -> dict[str, str]: ...

def read_mesh(path: str | os.PathLike[str]) -> Mesh:
    """Reads a .off, .obj, .ply or .stl mesh, checked as `arap deform` checks it."""

def write_mesh(path: str | os.PathLike[str], mesh: Mesh, positions: Optional[npt.ArrayLike] = None,
               overwrite: bool = False, **settings: Any) -> None:
    """Writes `mesh`, with its vertices at `positions` when given, atomically; its stored normals turn by the
    rotations that the solver settings (energy, weights, as Solver takes them) fit to the motion; refuses to replace
    its own file unless overwrite=True."""

def read_scene(path: str | os.PathLike[str]) -> Scene:
    """Reads a scene file (.json), as `arap deform --scene` does."""

class Solver:
    """The ARAP solver of one mesh: factors once per constraint set, then iterates."""
    def __init__(self, positions: npt.ArrayLike, triangles: npt.ArrayLike, **settings: Any) -> None:
        """Settings as `arap deform` names them: energy ("spokes", "spokes-and-rims"), weights ("cotangent",
        "clamped", "uniform"), acceleration ("lbfgs", "none"), backend ("cholesky", "lu"), max_iterations,
        tolerance."""
    @overload
    def set_constraints(self, fixed: Sequence[int] = ..., handles: Sequence[Tuple[Sequence[int], npt.ArrayLike]] = ...,
                        region: Optional[Sequence[int]] = None) -> None:
        """Fixes `fixed` and moves each handle group (ids, 4 x 4 or 3 x 4 affine transform of the rest positions)."""
    @overload
    def set_constraints(self, constraints: Constraints) -> None:
        """Takes a scene's constraints."""
    def solve(self, max_iterations: Optional[int] = None, tolerance: Optional[float] = None) -> dict[str, Any]:
        """Iterates until settled or the cap; returns the report (iterations, converged, settled_distance, energy,
        max_step, plain_step, threads, solve_ms, iteration_ms)."""
    @property
    def positions(self) -> npt.NDArray[np.float64]:
        """The current positions, a copy."""
    @property
    def positions_view(self) -> npt.NDArray[np.float64]:
        """The current positions without a copy: read-only, updated in place by every later solve."""
    @property
    def rest_positions(self) -> npt.NDArray[np.float64]: ...
    @property
    def triangles(self) -> npt.NDArray[np.int32]: ...
    @property
    def settings(self) -> dict[str, Any]: ...
    @property
    def warnings(self) -> list[str]: ...
    def reset_to_rest(self) -> None: ...
    def bake(self) -> None: ...
