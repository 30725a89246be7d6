"""The Python module `arap`, used as a script would: numpy in and out, the same results as the `arap` executable bit
for bit, the library's sentences as exceptions, the GIL released while solving. CTest runs it with PYTHONPATH at the
built module and ARAP_EXECUTABLE, ARAP_DATA_DIR set (tests/CMakeLists.txt)."""

import filecmp
import itertools
import json
import os
import shutil
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import arap

DATA = os.environ.get("ARAP_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
EXECUTABLE = os.environ.get("ARAP_EXECUTABLE", "arap")


def bar():
    mesh = arap.read_mesh(os.path.join(DATA, "bar.off"))
    V, F = mesh.positions, mesh.triangles
    low, high = V[:, 1].min(), V[:, 1].max()
    bottom = np.flatnonzero(V[:, 1] <= low + 0.05 * (high - low))
    top = np.flatnonzero(V[:, 1] >= high - 0.05 * (high - low))
    return mesh, bottom, top


def test_bends_a_bar_with_numpy_in_and_out():
    mesh, bottom, top = bar()
    V, F = mesh.positions, mesh.triangles
    assert V.dtype == np.float64 and V.shape[1] == 3 and F.shape[1] == 3
    solver = arap.Solver(V, F.astype(np.int64), energy="spokes", acceleration="lbfgs")
    shift = np.eye(4)
    shift[:3, 3] = [0.5 * np.ptp(V[:, 1]), 0, 0]
    solver.set_constraints(fixed=bottom.tolist(), handles=[(top.tolist(), shift)])
    report = solver.solve(tolerance=1e-6)
    assert report.converged and report.iterations > 0
    U = solver.positions
    assert np.array_equal(U[bottom], V[bottom])  # fixed: not moved at all
    np.testing.assert_allclose(U[top], V[top] + shift[:3, 3], rtol=0, atol=1e-12)
    free = np.setdiff1d(np.arange(len(V)), np.concatenate([bottom, top]))
    assert np.all(np.abs(U[free] - V[free]).max(axis=1) > 0)  # everything between bends
    assert len(report.energy) == report.iterations and len(report.threads) == report.iterations
    assert solver.settings["energy"] == "spokes"


def test_gives_the_executables_result_bit_for_bit(tmp_path):
    scene_path = os.path.join(DATA, "bar.json")
    cli_output = tmp_path / "cli.off"
    subprocess.run([EXECUTABLE, "deform", "--scene", scene_path, "-o", str(cli_output), "--quiet"], check=True)
    scene = arap.read_scene(scene_path)
    mesh = arap.read_mesh(scene.mesh)
    solver = arap.Solver(mesh.positions, mesh.triangles, **scene.solver)
    solver.set_constraints(scene.constraints)
    solver.solve()
    assert np.array_equal(arap.read_mesh(cli_output).positions, solver.positions)
    python_output = tmp_path / "python.off"
    arap.write_mesh(python_output, mesh, solver.positions)
    assert filecmp.cmp(cli_output, python_output, shallow=False)


@pytest.mark.parametrize("acceleration", ["none", "lbfgs"])
def test_the_smoothed_rotations_give_the_executables_result_bit_for_bit(tmp_path, acceleration):
    mesh_path = os.path.join(DATA, "bar.off")
    scene_path = os.path.join(DATA, "bar.json")
    cli_output = tmp_path / "cli.off"
    settings = ["--energy", "smoothed-rotations", "--rotation-smoothness", "0.05", "--acceleration", acceleration,
                "--max-iterations", "30", "--tolerance", "0"]
    subprocess.run([EXECUTABLE, "deform", "--scene", scene_path, "-o", str(cli_output), "--quiet"] + settings,
                   check=True)
    scene = arap.read_scene(scene_path)
    mesh = arap.read_mesh(mesh_path)
    solver = arap.Solver(mesh, **{**scene.solver, "energy": "smoothed-rotations", "rotation_smoothness": 0.05,
                                  "acceleration": acceleration, "max_iterations": 30, "tolerance": 0})
    solver.set_constraints(scene.constraints)
    report = solver.solve()
    assert report.iterations == 30 and report.solver["rotation_smoothness"] == 0.05
    assert np.array_equal(arap.read_mesh(cli_output).positions, solver.positions)
    spokes = arap.Solver(mesh, **{**scene.solver, "energy": "spokes", "acceleration": "none", "max_iterations": 30,
                                       "tolerance": 0})
    spokes.set_constraints(scene.constraints)
    spokes.solve()
    assert np.abs(spokes.positions - solver.positions).max() > 1e-3 * np.ptp(mesh.positions, axis=0).max()


def test_positions_view_is_the_solvers_own_array_read_only():
    mesh, bottom, top = bar()
    solver = arap.Solver(mesh.positions, mesh.triangles, max_iterations=5)
    view = solver.positions_view
    assert not view.flags.writeable and np.shares_memory(view, solver.positions_view)
    assert not np.shares_memory(view, solver.positions)  # positions is a copy
    with pytest.raises(ValueError):
        view[0, 0] = 1.0
    lift = np.eye(4)
    lift[:3, 3] = [0, 0, 1.0]
    solver.set_constraints(fixed=bottom.tolist(), handles=[(top.tolist(), lift)])
    solver.solve()
    assert np.array_equal(view, solver.positions) and not np.array_equal(view, mesh.positions)
    del solver  # the view keeps the solver alive
    assert np.array_equal(view[top], mesh.positions[top] + lift[:3, 3])


def test_write_mesh_turns_stored_normals_with_the_solvers_settings(tmp_path):
    """A NOFF bar (every normal stored) deformed by the CLI with spokes cells, and by Python: write_mesh given the same
    energy writes the same bytes; with its default cells the normals differ."""
    mesh, _, _ = bar()
    V, F = mesh.positions, mesh.triangles
    normals = V - V.mean(axis=0)
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    noff = tmp_path / "bar.noff.off"
    with open(noff, "w") as out:
        out.write(f"NOFF\n{len(V)} {len(F)} 0\n")
        out.writelines(" ".join(repr(float(x)) for x in (*p, *n)) + "\n" for p, n in zip(V, normals))
        out.writelines(f"3 {a} {b} {c}\n" for a, b, c in F)
    with open(os.path.join(DATA, "bar.json")) as source:
        scene = json.load(source)
    scene["mesh"] = str(noff)
    scene["solver"] = dict(scene.get("solver", {}), energy="spokes")
    scene_path = tmp_path / "scene.json"
    scene_path.write_text(json.dumps(scene))
    cli_output = tmp_path / "cli.off"
    subprocess.run([EXECUTABLE, "deform", "--scene", str(scene_path), "-o", str(cli_output), "--quiet"], check=True)

    loaded = arap.read_scene(scene_path)
    document = arap.read_mesh(noff)
    solver = arap.Solver(document.positions, document.triangles, **loaded.solver)
    solver.set_constraints(loaded.constraints)
    solver.solve()
    spokes, default = tmp_path / "spokes.off", tmp_path / "default.off"
    arap.write_mesh(spokes, document, solver.positions, energy="spokes")
    arap.write_mesh(default, document, solver.positions)
    assert filecmp.cmp(cli_output, spokes, shallow=False)
    assert not filecmp.cmp(cli_output, default, shallow=False)
    with pytest.raises(arap.InputError, match="energy"):
        arap.write_mesh(tmp_path / "never.off", document, solver.positions, energy="springs")
    assert not (tmp_path / "never.off").exists()


def test_raises_the_librarys_sentences(tmp_path):
    missing = tmp_path / "missing.off"
    with pytest.raises(arap.InputError, match="missing.off"):
        arap.read_mesh(missing)
    mesh, bottom, top = bar()
    with pytest.raises(arap.InputError, match="energy"):
        arap.Solver(mesh.positions, mesh.triangles, energy="springs")
    solver = arap.Solver(mesh.positions, mesh.triangles)
    with pytest.raises(arap.InputError, match="vertex"):
        solver.set_constraints(fixed=[len(mesh.positions) + 5])
    with pytest.raises(arap.InputError, match=r"handles\[0\]"):
        solver.set_constraints(handles=[(top.tolist(), np.ones((2, 4)))])
    with pytest.raises(arap.OutputError, match="it is the input file"):
        arap.write_mesh(mesh.source, mesh)
    assert issubclass(arap.InputError, ValueError) and issubclass(arap.OutputError, OSError)


def test_releases_the_gil_while_solving():
    mesh, bottom, top = bar()
    solver = arap.Solver(mesh.positions, mesh.triangles, tolerance=0, max_iterations=400)
    lift = np.eye(4)
    lift[:3, 3] = [0, 0, 1.0]
    solver.set_constraints(fixed=bottom.tolist(), handles=[(top.tolist(), lift)])
    ticks = 0
    done = threading.Event()

    def solve():
        solver.solve()
        done.set()

    worker = threading.Thread(target=solve)
    worker.start()
    while not done.is_set():
        ticks += 1  # Python runs here only while the solver has let go of the GIL.
        time.sleep(0.001)
    worker.join()
    assert ticks > 5


def pulled_bar():
    """The bar, its bottom fixed and its top moved by 0.5 along x: V, F (int64), bottom, top, the constrained ids
    b with their targets bc (libigl's form), and the top's transform (ours)."""
    mesh, bottom, top = bar()
    V, F = mesh.positions, mesh.triangles.astype(np.int64)
    b = np.concatenate([bottom, top]).astype(np.int64)
    bc = V[b].copy()
    bc[len(bottom):, 0] += 0.5
    shift = np.eye(4)
    shift[0, 3] = 0.5
    return V, F, bottom, top, b, bc, shift


def plain_iterations(V, F, bottom, top, shift, iterations):
    """Our positions after `iterations` plain iterations (libigl's iteration, step for step)."""
    solver = arap.Solver(V, F, energy="spokes", acceleration="none", max_iterations=iterations, tolerance=0)
    solver.set_constraints(fixed=bottom.tolist(), handles=[(top.tolist(), shift)])
    solver.solve()
    return solver.positions


def diagonal_of(V):
    return np.linalg.norm(V.max(axis=0) - V.min(axis=0))


def test_agrees_with_libigl_on_a_bar():
    igl = pytest.importorskip("igl", reason="libigl's Python module (pip install libigl==2.6.3) is not installed")
    V, F, bottom, top, b, bc, shift = pulled_bar()
    data = igl.ARAPData()
    data.energy = igl.ARAP_ENERGY_TYPE_SPOKES
    data.max_iter = 10
    igl.arap_precomputation(V, F, 3, b, data)
    initial = V.copy()
    initial[b] = bc
    U = igl.arap_solve(bc, data, initial)
    # libigl fits rotations in single precision: see src/bench/peers/libigl_rotation_check.py.
    assert np.abs(plain_iterations(V, F, bottom, top, shift, 10) - U).max() / diagonal_of(V) < 1e-4


def test_one_iteration_equals_libigls_weights_and_global_step_with_double_rotations():
    # libigl's arap_solve fits rotations in single precision (above: 1e-4); its cotangent Laplacian with a double
    # SVD and an exact global step (the benchmark's libigl_rotation_check.py) is the same iteration as ours.
    pytest.importorskip("igl", reason="libigl's Python module (pip install libigl==2.6.3) is not installed")
    pytest.importorskip("scipy", reason="scipy is not installed")
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "src", "bench", "peers"))
    import libigl_rotation_check as check

    V, F, bottom, top, b, bc, shift = pulled_bar()
    S, global_step = check.covariances_and_global_step(V, F, b, bc)
    X = global_step(check.closest_rotations(S))
    initial = V.copy()
    initial[b] = bc
    diagonal = diagonal_of(V)
    assert np.abs(X - initial).max() / diagonal > 1e-3  # the step moves the free vertices
    assert np.abs(plain_iterations(V, F, bottom, top, shift, 1) - X).max() / diagonal < 1e-9


def planar_sheet():
    """A 17 by 9 grid of the plane z = 0, its squares split along alternating diagonals and its inner vertices
    jittered in the plane; its left column fixed and its right column turned 40 degrees about its centre and
    moved 0.8 along y. V, F (int64), left, right, the constrained ids b with their targets bc (libigl's form, in the plane),
    and the right column's transform (ours)."""
    columns, rows = 17, 9
    x, y = np.meshgrid(np.linspace(0, 4, columns), np.linspace(0, 2, rows))
    V = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)])
    inner = (x.ravel() > 0) & (x.ravel() < 4) & (y.ravel() > 0) & (y.ravel() < 2)
    jitter = np.random.default_rng(7).uniform(-0.06, 0.06, (inner.sum(), 2))
    V[inner, :2] += jitter
    F = []
    for r in range(rows - 1):
        for c in range(columns - 1):
            a, b, d, e = r * columns + c, r * columns + c + 1, (r + 1) * columns + c, (r + 1) * columns + c + 1
            F += [[a, b, e], [a, e, d]] if (r + c) % 2 else [[a, b, d], [b, e, d]]
    F = np.array(F, dtype=np.int64)
    left = np.flatnonzero(V[:, 0] == 0)
    right = np.flatnonzero(V[:, 0] == 4)
    angle = np.radians(40)
    turn = np.eye(4)
    turn[:2, :2] = [[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]]
    centre = V[right].mean(axis=0)
    move = np.eye(4)
    move[:3, 3] = centre + [0, 0.8, 0]
    back = np.eye(4)
    back[:3, 3] = -centre
    transform = move @ turn @ back
    b = np.concatenate([left, right]).astype(np.int64)
    bc = np.vstack([V[left], (V[right] @ transform[:3, :3].T) + transform[:3, 3]])[:, :2]
    return V, F, left, right, b, bc, transform


@pytest.mark.parametrize("energy", ["elements", "spokes-and-rims"])
def test_a_flat_mesh_moved_in_its_plane_is_libigls_two_dimensional_arap(energy):
    # libigl's default in the plane is the elements energy. Its rotations there are fitted in the plane, in double
    # precision: a triangle turned over in the plane stays turned over, as ours do for a flat mesh.
    igl = pytest.importorskip("igl", reason="libigl's Python module (pip install libigl==2.6.3) is not installed")
    V, F, left, right, b, bc, transform = planar_sheet()
    data = igl.ARAPData()
    data.energy = {"elements": igl.ARAP_ENERGY_TYPE_ELEMENTS,
                   "spokes-and-rims": igl.ARAP_ENERGY_TYPE_SPOKES_AND_RIMS}[energy]
    data.max_iter = 10
    V2 = np.ascontiguousarray(V[:, :2])
    igl.arap_precomputation(V2, F, 2, b, data)
    initial = V2.copy()
    initial[b] = bc
    U = igl.arap_solve(np.ascontiguousarray(bc), data, initial)
    solver = arap.Solver(V, F, energy=energy, acceleration="none", max_iterations=10, tolerance=0)
    solver.set_constraints(fixed=left.tolist(), handles=[(right.tolist(), transform)])
    solver.solve()
    ours = solver.positions
    diagonal = diagonal_of(V)
    assert np.abs(ours[:, 2]).max() / diagonal < 1e-12  # in-plane constraints keep the sheet in its plane
    assert np.abs(ours[:, :2] - V2).max() / diagonal > 0.05  # the sheet did bend
    assert np.abs(ours[:, :2] - U).max() / diagonal < 1e-9


def solid_bar():
    """A solid bar of 2 x 6 x 2 unit cubes, each split into six tetrahedra around its diagonal (Kuhn's subdivision),
    its inner vertices jittered; its bottom fixed and its top moved 1.5 along x. V, T (int64, positively oriented),
    bottom, top, the constrained ids b with their targets bc (libigl's form), and the top's transform (ours)."""
    counts = (2, 6, 2)
    grid = np.stack(np.meshgrid(*[np.arange(c + 1) for c in counts], indexing="ij"), -1).reshape(-1, 3)
    V = grid.astype(float)
    index = lambda at: (at[0] * (counts[1] + 1) + at[1]) * (counts[2] + 1) + at[2]
    T = []
    for cube in itertools.product(*[range(c) for c in counts]):
        for order in itertools.permutations(range(3)):
            at = list(cube)
            corners = [index(at)]
            for axis in order:
                at[axis] += 1
                corners.append(index(at))
            T.append(corners)
    T = np.array(T, dtype=np.int64)
    inner = (grid > 0).all(axis=1) & (grid < counts).all(axis=1)
    V[inner] += np.random.default_rng(3).uniform(-0.15, 0.15, (inner.sum(), 3))
    volume = np.einsum("ij,ij->i", np.cross(V[T[:, 1]] - V[T[:, 0]], V[T[:, 2]] - V[T[:, 0]]), V[T[:, 3]] - V[T[:, 0]])
    T[volume < 0] = T[volume < 0][:, [0, 2, 1, 3]]
    bottom = np.flatnonzero(grid[:, 1] == 0)
    top = np.flatnonzero(grid[:, 1] == counts[1])
    b = np.concatenate([bottom, top]).astype(np.int64)
    bc = V[b].copy()
    bc[len(bottom):, 0] += 1.5
    shift = np.eye(4)
    shift[0, 3] = 1.5
    return V, T, bottom, top, b, bc, shift


def libigl_volume_iterations(igl, V, T, energy, b, bc, iterations):
    """`iterations` of libigl's ARAP on the tetrahedra T with rotations fitted in double precision: libigl's
    cotangent entries (its tetrahedra's edges [1 2; 2 0; 0 1; 3 0; 3 1; 3 2]) and its fit_rotations, for the
    elements energy (a rotation per tetrahedron) or the spokes (per vertex), then the exact global step."""
    import scipy.sparse.linalg

    edges = np.array([[1, 2], [2, 0], [0, 1], [3, 0], [3, 1], [3, 2]])
    C = igl.cotmatrix_entries(V, T)
    source, dest = T[:, edges[:, 0]], T[:, edges[:, 1]]
    rest = V[source] - V[dest]  # #T by 6 by 3
    n = V.shape[0]
    A = (-igl.cotmatrix(V, T)).tocsr()
    free = np.ones(n, bool)
    free[b] = False
    factor = scipy.sparse.linalg.splu(A[free][:, free].tocsc())
    coupling = A[free][:, ~free]

    def fit(S):  # libigl stacks S as (3 k) by 3, row r * k + m holding row r of S_m, and returns 3 by (3 k)
        k = S.shape[0]
        stacked = np.ascontiguousarray(S.transpose(1, 0, 2).reshape(-1, 3))
        return igl.fit_rotations(stacked, False).reshape(3, k, 3).transpose(1, 0, 2)

    U = V.copy()
    U[b] = bc
    for _ in range(iterations):
        S = np.einsum("te,tei,tej->teij", C, rest, U[source] - U[dest])
        rhs = np.zeros((n, 3))
        if energy == "elements":
            R = fit(S.sum(axis=1))
            fitted = np.einsum("te,tij,tej->tei", C, R, rest)
        else:
            R = fit(spoke_covariances(S, source, dest, n))
            fitted = 0.5 * np.einsum("te,teij,tej->tei", C, R[source] + R[dest], rest)
        np.add.at(rhs, source, fitted)
        np.add.at(rhs, dest, -fitted)
        U = U.copy()
        U[free] = factor.solve(rhs[free] - coupling @ U[~free])
    return U


def spoke_covariances(S, source, dest, n):
    """Each vertex's S_i = sum_j w_ij e_ij e'_ij^T from the edges' terms S (#T by 6 by 3 by 3), both ends alike."""
    total = np.zeros((n, 3, 3))
    np.add.at(total, source, S)
    np.add.at(total, dest, S)
    return total


@pytest.mark.parametrize("energy", ["elements", "spokes"])
def test_a_tetrahedral_mesh_is_libigls_volume_arap(energy):
    # libigl's ARAP on tetrahedra (its default there is the elements energy; spokes-and-rims it leaves out for
    # tetrahedra). arap_solve fits rotations in single precision (1e-4 of the diagonal); with libigl's weights
    # and its double-precision fit, the iteration is ours to 1e-9 after the same iterations.
    igl = pytest.importorskip("igl", reason="libigl's Python module (pip install libigl==2.6.3) is not installed")
    pytest.importorskip("scipy", reason="scipy is not installed")
    V, T, bottom, top, b, bc, shift = solid_bar()
    iterations = 10
    solver = arap.Solver(V, T, energy=energy, acceleration="none", max_iterations=iterations, tolerance=0)
    solver.set_constraints(fixed=bottom.tolist(), handles=[(top.tolist(), shift)])
    solver.solve()
    ours = solver.positions
    diagonal = diagonal_of(V)
    assert np.abs(ours - V).max() / diagonal > 0.1  # the bar did bend
    double = libigl_volume_iterations(igl, V, T, energy, b, bc, iterations)
    assert np.abs(ours - double).max() / diagonal < 1e-9
    data = igl.ARAPData()
    data.energy = {"elements": igl.ARAP_ENERGY_TYPE_ELEMENTS, "spokes": igl.ARAP_ENERGY_TYPE_SPOKES}[energy]
    data.max_iter = iterations
    igl.arap_precomputation(V, T, 3, b, data)
    initial = V.copy()
    initial[b] = bc
    U = igl.arap_solve(bc, data, initial)
    assert np.abs(ours - U).max() / diagonal < 1e-4


def test_fill_bends_a_closed_surface_as_the_executables_fill_does(tmp_path):
    if shutil.which(os.environ.get("ARAP_TETGEN", "tetgen")) is None:
        pytest.skip("TetGen's tetgen program is not installed (sudo apt-get install tetgen).")
    scene_path = os.path.join(DATA, "bar.json")
    cli_output = tmp_path / "cli.off"
    subprocess.run([EXECUTABLE, "deform", "--scene", scene_path, "--fill", "-o", str(cli_output), "--quiet"],
                   check=True)
    scene = arap.read_scene(scene_path)
    mesh = arap.read_mesh(scene.mesh)
    positions, tetrahedra = arap.fill(mesh)
    n = len(mesh.positions)
    assert len(positions) > n and tetrahedra.shape[1] == 4
    assert np.array_equal(positions[:n], mesh.positions)  # the surface's vertices first, exactly
    solver = arap.Solver(positions, tetrahedra, **scene.solver)
    solver.set_constraints(scene.constraints)
    solver.solve()
    python_output = tmp_path / "python.off"
    arap.write_mesh(python_output, mesh, solver.positions[:n])
    assert filecmp.cmp(cli_output, python_output, shallow=False)
    with pytest.raises(arap.InputError, match="grid.off: the surface has .* edges on a hole"):
        arap.fill(arap.read_mesh(os.path.join(DATA, "grid.off")))


def test_select_chooses_what_a_scene_selector_chooses():
    mesh, bottom, top = bar()
    V = mesh.positions
    chosen = arap.select(mesh, {"lowest": 0.05})
    assert chosen.dtype.kind == "i" and np.array_equal(chosen, bottom)
    assert np.array_equal(arap.select(mesh, [{"highest": 0.05}, {"lowest": 0.05, "axis": "y"}]),
                          np.union1d(bottom, top))
    low, high = V.min(axis=0), V.max(axis=0)
    centre, radius = low + [0.5, 1, 0.5] * (high - low), 0.1 * np.linalg.norm(high - low)
    expected = np.flatnonzero(np.linalg.norm(V - centre, axis=1) <= radius)
    assert len(expected) > 1
    fraction = arap.select(mesh, {"sphere": {"center": [0.5, 1, 0.5], "radius": 0.1}, "units": "fraction"})
    assert np.array_equal(fraction, expected)
    with pytest.raises(arap.InputError, match=r"^selector\.sphere\.radius: expected a number > 0, found the string"):
        arap.select(mesh, {"sphere": {"center": [0, 0, 0], "radius": "big"}})
    with pytest.raises(arap.InputError, match=r"^selector\[1\]: the box .* chose no vertex"):
        arap.select(mesh, [{"lowest": 0.1}, {"box": {"min": [100, 0, 0], "max": [101, 1, 1]}}])
    # numpy values are taken as the numbers they hold: a vertex's own position is the centre of a sphere.
    assert np.array_equal(arap.select(mesh, {"rings": np.int64(0), "around": V[top[3]]}), [top[3]])
    with pytest.raises(arap.InputError, match="cannot be written as JSON"):
        arap.select(mesh, {"lowest": float("nan")})
    with pytest.raises(arap.InputError, match="a set is not a JSON value"):
        arap.select(mesh, {"lowest": {0.1}})


def test_read_scene_resolves_its_selectors_against_the_mesh_it_is_given(tmp_path):
    mesh, bottom, top = bar()
    (tmp_path / "top.txt").write_text(" ".join(str(v) for v in top) + "\n")
    scene_path = tmp_path / "ends.json"
    scene_path.write_text(json.dumps({"mesh": os.path.abspath(mesh.source), "fixed": {"lowest": 0.05},
                                      "handles": [{"vertices": {"file": "top.txt"}, "translate": [20, 0, 0]}]}))
    unresolved = arap.read_scene(scene_path)
    assert os.path.samefile(unresolved.mesh, mesh.source)
    with pytest.raises(arap.InputError, match=r"ends\.json: fixed: the lowest 5% along y is a selector, which needs "
                                              r"the mesh; read the scene with arap\.read_scene\(path, mesh\)"):
        unresolved.constraints
    scene = arap.read_scene(scene_path, mesh)
    assert scene.constraints.fixed == bottom.tolist()
    assert scene.constraints.handles == [top.tolist()]
    solver = arap.Solver(mesh.positions, mesh.triangles)
    solver.set_constraints(scene.constraints)
    solver.solve()
    np.testing.assert_allclose(solver.positions[top], mesh.positions[top] + [20, 0, 0], rtol=0, atol=1e-12)
    # With the mesh, the scene's ids are checked against it too.
    (tmp_path / "top.txt").write_text(f"{len(mesh.positions)}\n")
    with pytest.raises(arap.InputError, match=r"ends\.json: handles\[0\]\.vertices\.file: .*top\.txt: line 1: vertex "
                                              rf"{len(mesh.positions)} is out of range"):
        arap.read_scene(scene_path, mesh)
