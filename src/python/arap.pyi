"""As-Rigid-As-Possible surface deformation (Sorkine & Alexa 2007): the solver, mesh files and scenes of libarap,
with numpy arrays (float64 #V x 3 positions, int #F x 3 triangles). Solver.solve() returns a Report, the same as
`arap deform --report` writes."""

import os
from typing import Any, Dict, Optional, Sequence, Tuple, Union, overload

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
    def fixed(self) -> list[int]:
        """The vertices that never move (ids)."""
    @property
    def handles(self) -> list[list[int]]:
        """Each handle group's vertices (ids)."""
    @property
    def region(self) -> Optional[list[int]]:
        """The only vertices that may move (ids), or None for all."""

class Mesh:
    """A mesh file as read: positions, triangles, and everything else it holds."""
    @property
    def positions(self) -> npt.NDArray[np.float64]:
        """#V x 3 float64, in the file's units."""
    @property
    def triangles(self) -> npt.NDArray[np.int32]:
        """#T x 3 vertex ids: the polygons fan-split from their first corner."""
    @property
    def face_count(self) -> int:
        """Polygons in the file."""
    @property
    def source(self) -> os.PathLike[str]:
        """The file it was read from."""

class Scene:
    """A scene file: the mesh it names, its constraints and the solver settings it overrides."""
    @property
    def mesh(self) -> Optional[os.PathLike[str]]:
        """The mesh's path (resolved against the scene's folder), or None."""
    @property
    def constraints(self) -> Constraints:
        """Its constraints (Solver.set_constraints takes them); raises InputError when the scene chooses vertices by
        selectors and was read without its mesh (read it with read_scene(path, mesh))."""
    @property
    def baked_count(self) -> int:
        """Earlier edits baked before its constraints apply."""
    @property
    def solver(self) -> dict[str, Union[int, float, str]]:
        """The settings it overrides, typed as Solver takes them ({'energy': 'spokes', 'max_iterations': 50}): pass
        them on as Solver(mesh, **scene.solver)."""

class Report:
    """What Solver.solve() did: the report `arap deform --report` writes, with the same values (to_dict() gives its
    JSON object). Distances to the settled shape are fractions of the rest pose's bounding-box diagonal, other
    lengths are in the mesh's units, times in milliseconds; a per-iteration list has one entry per iteration."""
    @property
    def input(self) -> Optional[str]:
        """The mesh file the solver's mesh was read from (Solver(mesh)), or None (Solver(positions, triangles))."""
    @property
    def output(self) -> Optional[str]:
        """The mesh file written: always None here (write_mesh comes after the report; the CLI's names its -o)."""
    @property
    def vertices(self) -> int:
        """Vertices of the mesh."""
    @property
    def faces(self) -> Optional[int]:
        """Polygons of the mesh file (Solver(mesh)), or None (Solver(positions, triangles))."""
    @property
    def triangles(self) -> int:
        """Triangles the solver works on (0 for a volume)."""
    @property
    def tetrahedra(self) -> int:
        """Tetrahedra the solver works on (0 for a surface)."""
    @property
    def iterations(self) -> int:
        """Iterations this solve ran."""
    @property
    def converged(self) -> bool:
        """True when the solve settled within the tolerance (a fraction of the diagonal)."""
    @property
    def diagonal(self) -> float:
        """The rest pose's bounding-box diagonal, in the mesh's units: what the distances are fractions of."""
    @property
    def settled_distance(self) -> Optional[float]:
        """The last iterate's estimated distance to the settled shape, a fraction of the diagonal; None while the
        solver has no estimate."""
    @property
    def energy(self) -> list[float]:
        """The ARAP energy after each iteration (mesh units squared)."""
    @property
    def max_step(self) -> list[float]:
        """The largest distance a vertex moved in each iteration, in the mesh's units."""
    @property
    def settled_distances(self) -> list[Optional[float]]:
        """Each iteration's settled_distance: a fraction of the diagonal, or None while unknown."""
    @property
    def contraction(self) -> list[Optional[float]]:
        """Each iteration's estimated contraction rate of the plain iteration (no unit; None while unknown)."""
    @property
    def plain_step(self) -> list[bool]:
        """For each iteration, True when it took the plain local/global step (not an accelerated one)."""
    @property
    def threads(self) -> list[int]:
        """The threads each iteration ran on."""
    @property
    def load_ms(self) -> Optional[float]:
        """Milliseconds reading the mesh file: None here (the CLI's timings_ms.load)."""
    @property
    def precompute_ms(self) -> float:
        """Milliseconds of the latest weights and factorization (timings_ms.precompute)."""
    @property
    def solve_ms(self) -> float:
        """Milliseconds of all iterations (timings_ms.solve)."""
    @property
    def local_ms(self) -> list[float]:
        """Milliseconds of each iteration's rotation fit (iteration_timings_ms.local)."""
    @property
    def rhs_ms(self) -> list[float]:
        """Milliseconds of each iteration's right-hand side (iteration_timings_ms.rhs)."""
    @property
    def global_ms(self) -> list[float]:
        """Milliseconds of each iteration's back-substitution (iteration_timings_ms.global)."""
    @property
    def solver(self) -> dict[str, Union[int, float, str]]:
        """The settings solved with, as Solver takes them: {'max_iterations': int, 'tolerance': float, ...}."""
    @property
    def warnings(self) -> list[str]:
        """The solver's warnings from the latest set_constraints (one sentence each)."""
    @property
    def free_vertices(self) -> int:
        """Vertices the global step solved for."""
    @property
    def region_vertices(self) -> Optional[int]:
        """Vertices of the constraints' region, or None without one."""
    @property
    def domain_vertices(self) -> int:
        """Vertices the solve worked on (the free ones' cells and their neighbours)."""
    def to_dict(self) -> dict[str, Any]:
        """The report as the JSON object `arap deform --report` writes, key for key (times under 'timings_ms' and
        'iteration_timings_ms', settings under 'solver'): a new dict of plain Python values each call."""

def read_mesh(path: Union[str, os.PathLike[str]]) -> Mesh:
    """Reads a .off, .obj, .ply or .stl mesh, checked as `arap deform` checks it; raises InputError naming the file
    and the place."""

def write_mesh(path: Union[str, os.PathLike[str]], mesh: Mesh, positions: Optional[npt.ArrayLike] = None,
               overwrite: bool = False, *, energy: str = 'spokes-and-rims', rotation_smoothness: float = 0.02,
               weights: str = 'cotangent') -> None:
    """Writes `mesh` (with its vertices at `positions`, #V x 3, when given) as the extension says, atomically; its
    stored normals turn by the rotations that `energy`, `rotation_smoothness` and `weights` (as Solver takes them)
    fit to the motion. An OBJ gets its own material library beside it, named after it, with any texture outside the
    output's folder copied beside it. Refuses to replace the file the mesh was read from unless overwrite=True;
    raises OutputError, and InputError for a setting it does not take."""

def read_scene(path: Union[str, os.PathLike[str]], mesh: Optional[Mesh] = None) -> Scene:
    """Reads a scene file (.json), as `arap deform --scene` does. With `mesh`, resolves the scene's vertex selectors
    ({"lowest": 0.1}, {"sphere": ...}, ...) against the mesh's rest positions and checks its ids against the mesh;
    without it, the constraints of a scene with selectors raise InputError. Raises InputError naming the file and
    the key."""

def fill(mesh: Mesh) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int32]]:
    """Fills the closed surface `mesh` with tetrahedra, as `arap deform --fill` does (TetGen's `tetgen` program):
    (positions, tetrahedra), the mesh's vertices first and exactly as they are, then those added inside, and #T x 4
    vertex ids, positively oriented. Solve with Solver(positions, tetrahedra), then write the surface back with
    write_mesh(path, mesh, solver.positions[:len(mesh.positions)]). Raises InputError for a surface with a hole, or
    when tetgen is missing or fails."""

def select(mesh: Mesh, selector: Union[Dict[str, Any], Sequence[Dict[str, Any]]]) -> npt.NDArray[np.int32]:
    """The ids (ascending) of the vertices of `mesh` that `selector` chooses: a dict as a scene writes one
    ({"box": {"min": [x, y, z], "max": [x, y, z]}}, {"sphere": {"center": [x, y, z], "radius": r}},
    {"plane": {"point": [x, y, z], "normal": [x, y, z]}}, {"lowest": f, "axis": "y"}, {"highest": f},
    {"rings": k, "around": [x, y, z]}, {"file": "ids.txt"}; "units": "fraction" scales points and radii by the
    bounding box), or a list of them for their union; numpy values (a row of mesh.positions as a point) are taken
    as the numbers they hold. A "file" is found relative to the current directory. Raises
    InputError naming the key when the selector is malformed or chooses no vertex."""

class Solver:
    """The ARAP solver of one mesh: factors once per constraint set, then iterates."""
    @overload
    def __init__(self, mesh: Mesh, *, max_iterations: int = 1000, tolerance: float = 0.0001,
                 acceleration: str = 'lbfgs', energy: str = 'spokes-and-rims', rotation_smoothness: float = 0.02,
                 weights: str = 'cotangent', backend: str = 'cholesky') -> None:
        """The solver of `mesh` (read_mesh's): its reports name the file and its face count. max_iterations: the
        iteration cap of a solve; tolerance: converged within this fraction of the bounding-box diagonal of the
        settled shape (0 runs exactly max_iterations); acceleration: 'lbfgs', 'anderson' or 'none'; energy:
        'spokes-and-rims', 'spokes', 'elements' or 'smoothed-rotations'; rotation_smoothness: α of
        'smoothed-rotations', as CGAL's; weights: 'cotangent', 'clamped' or 'uniform'; backend: 'cholesky' or 'lu'.
        Raises InputError for a value a setting does not take."""
    @overload
    def __init__(self, positions: npt.ArrayLike, triangles: npt.ArrayLike, *, max_iterations: int = 1000,
                 tolerance: float = 0.0001, acceleration: str = 'lbfgs', energy: str = 'spokes-and-rims',
                 rotation_smoothness: float = 0.02, weights: str = 'cotangent', backend: str = 'cholesky') -> None:
        """The solver of the mesh with rest positions `positions` (#V x 3) and `triangles` (#F x 3 vertex ids), or
        of the volume with tetrahedra (#T x 4 vertex ids, positively oriented) in their place; settings as for
        Solver(mesh). Its reports have no input file and no face count (None)."""
    @overload
    def set_constraints(self, fixed: Sequence[int] = ..., handles: Sequence[Tuple[Sequence[int], npt.ArrayLike]] = ...,
                        region: Optional[Sequence[int]] = None) -> None:
        """Fixes `fixed` (vertex ids) and moves each handle group (ids, transform) by its 4 x 4 (last row 0 0 0 1)
        or 3 x 4 affine transform of the rest positions; `region` limits what may move. Raises InputError naming the
        handle group for a transform of another shape."""
    @overload
    def set_constraints(self, constraints: Constraints) -> None:
        """Takes a scene's constraints (Scene.constraints)."""
    def solve(self, max_iterations: Optional[int] = None, tolerance: Optional[float] = None) -> Report:
        """Iterates until settled within `tolerance` (a fraction of the diagonal) or at `max_iterations` (given, they
        stay the solver's settings); returns the Report, the same as `arap deform --report` writes."""
    @property
    def positions(self) -> npt.NDArray[np.float64]:
        """The current positions (#V x 3 float64, a copy)."""
    @property
    def positions_view(self) -> npt.NDArray[np.float64]:
        """The current positions without a copy: read-only, updated in place by every later solve, set_constraints,
        reset_to_rest or bake; it keeps the solver alive."""
    @property
    def rest_positions(self) -> npt.NDArray[np.float64]:
        """The rest pose (#V x 3 float64, a copy): the mesh's positions, or the shape the latest bake() kept."""
    @property
    def triangles(self) -> npt.NDArray[np.int32]:
        """The triangles (#F x 3 vertex ids; none for a volume)."""
    @property
    def tetrahedra(self) -> npt.NDArray[np.int32]:
        """The tetrahedra (#T x 4 vertex ids; none for a surface)."""
    @property
    def settings(self) -> dict[str, Union[int, float, str]]:
        """Every setting as Solver takes them: {'max_iterations': 1000, 'tolerance': 0.0001, ...}."""
    @property
    def warnings(self) -> list[str]:
        """The warnings of the latest set_constraints, one sentence each."""
    def reset_to_rest(self) -> None:
        """Puts every vertex back at its rest position (constrained ones at their targets)."""
    def bake(self) -> None:
        """Makes the current shape the rest pose, so that the next set_constraints starts a new edit from it."""
