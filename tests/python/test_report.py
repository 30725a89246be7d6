"""Solver.solve()'s Report: the same report as `arap deform --report` writes, key for key and value for value, with
read-only documented attributes. Run as test_arap.py is (ARAP_EXECUTABLE, ARAP_DATA_DIR)."""

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import arap

DATA = os.environ.get("ARAP_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
EXECUTABLE = os.environ.get("ARAP_EXECUTABLE", "arap")
SCENE = os.path.join(DATA, "bar.json")

# The keys whose values may differ between the CLI's report and Python's: wall-clock times (of every run, the CLI's
# as Python's; Python reads no file in solve(), so its load time is None) ...
WALL_CLOCK = {("timings_ms", "load"), ("timings_ms", "precompute"), ("timings_ms", "solve"),
              ("iteration_timings_ms", "local"), ("iteration_timings_ms", "rhs"), ("iteration_timings_ms", "global")}
# ... and the mesh file written, which Python's solve() cannot know (write_mesh comes after it; None). The input is
# known to both: Solver(mesh) keeps the file read_mesh read.
UNKNOWN_TO_PYTHON = {("output",)}
# Both run the same code on the same input, so their numbers agree to round-off at most, relative to each number.
RELATIVE_TOLERANCE = 1e-12
# The team size of each iteration is chosen by timing iterations (it does not change the result): one thread for both
# runs makes "threads" the same too.
ONE_THREAD = dict(os.environ, OMP_NUM_THREADS="1")

PYTHON_REPORT = """
import json, sys
import arap
scene = arap.read_scene(sys.argv[1])
solver = arap.Solver(arap.read_mesh(scene.mesh), **scene.solver)
solver.set_constraints(scene.constraints)
print(json.dumps(solver.solve().to_dict()))
"""


def differences(cli, python, path=()):
    """Where `python` differs from `cli`, as (key path, CLI's value, Python's) triples, recursing into objects (whose
    keys must come in the same order) and lists (of the same length)."""
    if path in WALL_CLOCK or path in UNKNOWN_TO_PYTHON:
        return []
    if isinstance(cli, dict):
        if not isinstance(python, dict) or list(cli) != list(python):
            return [(path, cli, python)]
        return [d for key in cli for d in differences(cli[key], python[key], path + (key,))]
    if isinstance(cli, list):
        if not isinstance(python, list) or len(cli) != len(python):
            return [(path, cli, python)]
        return [d for i, (a, b) in enumerate(zip(cli, python)) for d in differences(a, b, path + (i,))]
    if type(cli) is not type(python):  # an int is not a float, a bool not an int, None only None
        return [(path, cli, python)]
    if isinstance(cli, float):
        return [] if math.isclose(cli, python, rel_tol=RELATIVE_TOLERANCE, abs_tol=0) else [(path, cli, python)]
    return [] if cli == python else [(path, cli, python)]


def leaf(report, path):
    for key in path:
        report = report[key]
    return report


def test_python_and_the_executable_give_one_report_key_for_key(tmp_path):
    output = tmp_path / "bar.off"
    cli_report = tmp_path / "report.json"
    subprocess.run([EXECUTABLE, "deform", "--scene", SCENE, "-o", str(output), "--quiet", "--report",
                    str(cli_report)], check=True, env=ONE_THREAD)
    with open(cli_report) as source:
        cli = json.load(source)
    run = subprocess.run([sys.executable, "-c", PYTHON_REPORT, SCENE], check=True, env=ONE_THREAD,
                         capture_output=True, text=True)
    python = json.loads(run.stdout)

    assert differences(cli, python) == []
    assert list(python) == list(cli)
    # What may differ is still there, of the same form.
    assert python["output"] is None and cli["output"] == str(output)
    assert python["input"] == cli["input"] == os.fspath(arap.read_scene(SCENE).mesh)
    assert python["timings_ms"]["load"] is None and cli["timings_ms"]["load"] >= 0
    for key in ("precompute", "solve"):
        assert python["timings_ms"][key] >= 0 and cli["timings_ms"][key] >= 0
    for key in ("local", "rhs", "global"):
        assert len(python["iteration_timings_ms"][key]) == len(cli["iteration_timings_ms"][key]) == cli["iterations"]
    # The values that were once reported differently (an absolute distance in Python): fractions of the diagonal.
    assert cli["converged"] and 0 < python["settled_distance"] < python["solver"]["tolerance"]
    assert python["threads"] == [1] * python["iterations"]


def test_the_comparison_sees_a_value_that_differs():
    """differences() is the test above: a number off by more than round-off, a key missing or moved, a list of
    another length, an int for a float each count."""
    report = {"a": 1.0, "b": [1, 2], "c": {"d": None}, "timings_ms": {"solve": 3.0}}
    assert differences(report, json.loads(json.dumps(report))) == []
    assert differences(report, dict(report, a=1.0 + 1e-9)) == [(("a",), 1.0, 1.0 + 1e-9)]
    assert differences(report, dict(report, b=[1])) != []
    assert differences(report, dict(report, a=1)) != []
    assert differences(report, {key: report[key] for key in ("b", "a", "c", "timings_ms")}) != []
    assert differences(report, dict(report, c={"d": 0})) != []
    assert differences(report, dict(report, timings_ms={"solve": 9.0})) == []  # a wall-clock time


# Every attribute of Report and where to_dict() has its value.
ATTRIBUTES = {
    "input": ("input",), "output": ("output",), "vertices": ("vertices",), "faces": ("faces",),
    "triangles": ("triangles",), "tetrahedra": ("tetrahedra",), "iterations": ("iterations",), "converged": ("converged",),
    "diagonal": ("diagonal",), "settled_distance": ("settled_distance",), "energy": ("energy",),
    "max_step": ("max_step",), "settled_distances": ("settled_distances",), "contraction": ("contraction",),
    "plain_step": ("plain_step",), "threads": ("threads",), "load_ms": ("timings_ms", "load"),
    "precompute_ms": ("timings_ms", "precompute"), "solve_ms": ("timings_ms", "solve"),
    "local_ms": ("iteration_timings_ms", "local"), "rhs_ms": ("iteration_timings_ms", "rhs"),
    "global_ms": ("iteration_timings_ms", "global"), "solver": ("solver",), "warnings": ("warnings",),
    "free_vertices": ("free_vertices",), "region_vertices": ("region_vertices",),
    "domain_vertices": ("domain_vertices",),
}


def leaves(report, path=()):
    """The key paths of `report`'s values that are not objects, and of the settings object (one attribute)."""
    if not isinstance(report, dict) or path == ("solver",):
        return [path]
    return [p for key, value in report.items() for p in leaves(value, path + (key,))]


def solved_bar(region=False):
    scene = arap.read_scene(SCENE)
    mesh = arap.read_mesh(scene.mesh)
    solver = arap.Solver(mesh, **scene.solver)
    constraints = scene.constraints
    handles = [(ids, np.eye(4)) for ids in constraints.handles]
    handles[0][1][:3, 3] = [10.0, -5.0, 0.0]
    every = list(range(len(mesh.positions))) if region else None
    solver.set_constraints(fixed=constraints.fixed, handles=handles, region=every)
    return mesh, solver, solver.solve()


def test_report_attributes_are_the_dicts_values_read_only_and_documented():
    mesh, solver, report = solved_bar(region=True)
    as_dict = report.to_dict()
    public = {name for name in vars(arap.Report) if not name.startswith("_")} - {"to_dict"}
    assert public == set(ATTRIBUTES)
    assert sorted(ATTRIBUTES.values()) == sorted(leaves(as_dict))  # every value of the dict is an attribute
    for name, path in ATTRIBUTES.items():
        assert getattr(report, name) == leaf(as_dict, path), name
        with pytest.raises(AttributeError):
            setattr(report, name, None)
        doc = vars(arap.Report)[name].__doc__
        assert doc and len(doc) > 20, name
        if name.endswith("_ms"):
            assert "Milliseconds" in doc, name
    for name in ("settled_distance", "settled_distances", "diagonal"):
        assert "fraction" in vars(arap.Report)[name].__doc__ or "diagonal" in vars(arap.Report)[name].__doc__

    assert report.input == os.fspath(mesh.source) and report.faces == mesh.face_count
    assert report.output is None and report.load_ms is None
    assert report.region_vertices == report.vertices == len(mesh.positions)
    assert report.converged and len(report.energy) == report.iterations
    assert report.solver == solver.settings
    assert report.diagonal == pytest.approx(np.linalg.norm(np.ptp(mesh.positions, axis=0)), rel=1e-15)
    as_dict["iterations"] = -1
    assert report.to_dict()["iterations"] == report.iterations  # a new dict each call


def test_a_solver_of_arrays_reports_no_file_and_no_face_count():
    mesh = arap.read_mesh(os.path.join(DATA, "bar.off"))
    solver = arap.Solver(mesh.positions, mesh.triangles, max_iterations=3, tolerance=0)
    report = solver.solve()
    assert report.input is None and report.faces is None and report.region_vertices is None
    assert report.triangles == len(mesh.triangles) and report.iterations == 0  # nothing constrained: nothing free
    assert report.to_dict()["input"] is None and report.to_dict()["faces"] is None


def test_report_reads_as_a_sentence():
    _, solver, report = solved_bar()
    text = repr(report)
    assert text.startswith(f"<arap.Report: converged in {report.iterations} iterations, about ")
    assert "of the diagonal from the settled shape" in text
    assert f"{report.free_vertices} of {report.vertices} vertices free" in text and text.endswith("no warnings>")
    capped = solver.solve(max_iterations=1, tolerance=0)
    assert repr(capped).startswith("<arap.Report: not converged after 1 iteration, ")
