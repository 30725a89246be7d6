"""The module as a person and a type checker meet it: signatures that list the settings with the settings table's
defaults, a docstring on everything, stubs beside the module that match it, a wrong transform refused in a sentence,
and an import without numpy that says what to install. Run as test_arap.py is (ARAP_DATA_DIR)."""

import ast
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import arap

DATA = os.environ.get("ARAP_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
SOURCE_STUBS = os.path.join(os.path.dirname(__file__), "..", "..", "src", "python", "arap.pyi")


def bar():
    mesh = arap.read_mesh(os.path.join(DATA, "bar.off"))
    return mesh, arap.Solver(mesh)


def table_defaults():
    """The settings table's defaults, as a solver built with none given holds them (in the table's order)."""
    return bar()[1].settings


def keyword_only(doc, function):
    """The keyword-only parameters of each signature line of `function` in a pybind11 docstring, as (name, default)
    lists: pybind11 writes a default as its repr, and the annotation as its own version spells the type."""
    lines = [line for line in doc.splitlines() if line.lstrip("0123456789. ").startswith(function + "(")
             and line != function + "(*args, **kwargs)"]  # the line before pybind11's list of overloads
    assert lines, doc
    parameters = [line.split("*, ", 1)[1].rsplit(")", 1)[0] for line in lines]
    parameter = re.compile(r"(\w+): [^=]+ = ('[^']*'|[-+.\w]+)")
    return [[(name, ast.literal_eval(default)) for name, default in parameter.findall(part)] for part in parameters]


def test_solver_lists_its_settings_keyword_only_with_the_tables_defaults():
    defaults = table_defaults()
    assert list(defaults) == ["max_iterations", "tolerance", "acceleration", "energy", "rotation_smoothness", "weights",
                              "backend"]
    expected = list(defaults.items())
    # Solver(mesh, *, ...) and Solver(positions, triangles, *, ...)
    assert keyword_only(arap.Solver.__init__.__doc__, "__init__") == [expected, expected]
    mesh, _ = bar()
    with pytest.raises(TypeError):
        arap.Solver(mesh, 1000)  # keyword-only
    with pytest.raises(TypeError):
        arap.Solver(mesh, energie="spokes")  # no **kwargs that would take a misspelt setting
    solver = arap.Solver(mesh, max_iterations=7, tolerance=0, acceleration="none", energy="spokes",
                         weights="uniform", backend="lu")
    assert solver.settings == {"max_iterations": 7, "tolerance": 0.0, "acceleration": "none", "energy": "spokes",
                               "rotation_smoothness": 0.02, "weights": "uniform", "backend": "lu"}
    with pytest.raises(arap.InputError, match="tolerance"):
        arap.Solver(mesh, tolerance=-1.0)


def test_write_mesh_lists_the_settings_it_uses_with_the_tables_defaults():
    defaults = table_defaults()
    expected = [(key, defaults[key]) for key in ("energy", "rotation_smoothness", "weights")]
    assert keyword_only(arap.write_mesh.__doc__, "write_mesh") == [expected]


def test_a_scenes_settings_are_typed_as_solver_takes_them(tmp_path):
    scene = tmp_path / "scene.json"
    scene.write_text('{"mesh": "%s", "fixed": [0], "solver": {"max_iterations": 50, "tolerance": 1e-6, '
                     '"energy": "spokes"}}' % os.path.join(DATA, "bar.off").replace("\\", "/"))
    settings = arap.read_scene(scene).solver
    assert settings == {"max_iterations": 50, "tolerance": 1e-6, "energy": "spokes"}
    assert type(settings["max_iterations"]) is int and type(settings["tolerance"]) is float
    mesh, _ = bar()
    assert arap.Solver(mesh, **settings).settings == dict(table_defaults(), **settings)


def documented(doc, name=None):
    """`doc` says more than a pybind11 signature line."""
    if not doc:
        return False
    text = [line for line in doc.splitlines() if line.strip() and not (name and line.lstrip("0123456789. ").startswith(
        name + "(")) and line.strip() != "Overloaded function."]
    return len(" ".join(text)) > 15


def test_every_class_function_and_property_has_a_docstring():
    missing = []
    for name, value in vars(arap).items():
        if name.startswith("_"):
            continue
        if isinstance(value, type):
            if not documented(value.__doc__):
                missing.append(name)
            for member, attribute in vars(value).items():
                if member.startswith("_") and member != "__init__":
                    continue
                doc = attribute.__doc__
                if member == "__init__" and issubclass(value, Exception):
                    continue
                if not documented(doc, member):
                    missing.append(f"{name}.{member}")
        elif callable(value) and not documented(value.__doc__, name):
            missing.append(name)
    assert missing == []


def stub_tree():
    with open(os.path.join(os.path.dirname(arap.__file__), "arap.pyi")) as source:
        return ast.parse(source.read())


def test_the_stubs_lie_beside_the_module_as_the_source_has_them():
    folder = os.path.dirname(arap.__file__)
    assert os.path.isfile(os.path.join(folder, "py.typed"))
    with open(os.path.join(folder, "arap.pyi")) as beside:
        stubs = beside.read()
    if os.path.isfile(SOURCE_STUBS):  # the checkout's, when the test runs from it
        with open(SOURCE_STUBS) as source:
            assert stubs == source.read(), "the stubs beside the module are not the checkout's"


def public_members(cls):
    return {name for name in vars(cls) if not name.startswith("_")}


def stub_members(node):
    return {item.name for item in node.body if isinstance(item, ast.FunctionDef) and not item.name.startswith("_")}


def test_the_stubs_name_what_the_module_has_with_its_defaults():
    tree = stub_tree()
    classes = {node.name: node for node in tree.body if isinstance(node, ast.ClassDef)}
    functions = {node.name: node for node in tree.body if isinstance(node, ast.FunctionDef)}
    variables = {node.target.id for node in tree.body if isinstance(node, ast.AnnAssign)}
    module = {name for name in vars(arap) if not name.startswith("__")} | {"__version__"}
    assert set(classes) | set(functions) | variables == module
    for name, node in classes.items():
        assert stub_members(node) == public_members(getattr(arap, name)), name
        for item in node.body:
            if isinstance(item, ast.FunctionDef):
                assert ast.get_docstring(item), f"{name}.{item.name} has no docstring in the stubs"
    defaults = table_defaults()
    inits = [item for item in classes["Solver"].body if isinstance(item, ast.FunctionDef) and item.name == "__init__"]
    assert len(inits) == 2
    for init in inits:
        keywords = {arg.arg: ast.literal_eval(value) for arg, value in zip(init.args.kwonlyargs, init.args.kw_defaults)}
        assert list(keywords.items()) == list(defaults.items())
    write = functions["write_mesh"].args
    assert {arg.arg: ast.literal_eval(value) for arg, value in zip(write.kwonlyargs, write.kw_defaults)} == {
        key: defaults[key] for key in ("energy", "rotation_smoothness", "weights")}


@pytest.mark.parametrize("transform, found", [
    (np.eye(2), "2 by 2"),
    (np.eye(3), "3 by 3"),
    ([[1, 0, 0], [0, 1, 0]], "2 by 3"),
    ([[1, 0, 0, 0]] * 5, "5 by 4"),
    (np.zeros((2, 4, 4)), r"an array of shape \(2, 4, 4\)"),
    (np.zeros(16), "a vector of 16 numbers"),
    ("eye(4)", r"a str \('eye\(4\)'\)"),
    ([[1, 0, 0, 0], [0, 1, 0], [0, 0, 1, 0]], "inhomogeneous"),
    (None, "None"),
    (2.0, "a single number"),
])
def test_a_transform_of_the_wrong_shape_is_refused_naming_the_group_and_the_shape(transform, found):
    mesh, solver = bar()
    with pytest.raises(arap.InputError, match=r"^handles\[1\]: a transform is a 4 by 4 or 3 by 4 matrix.*" + found):
        solver.set_constraints(fixed=[0], handles=[([1], np.eye(4)), ([2], transform)])


def test_a_transform_that_is_not_affine_or_not_finite_is_refused():
    _, solver = bar()
    projective = np.eye(4)
    projective[3, 0] = 1
    with pytest.raises(arap.InputError, match=r"handles\[0\]: the last row of a 4 by 4 transform must be 0 0 0 1"):
        solver.set_constraints(handles=[([1], projective)])
    with pytest.raises(arap.InputError, match=r"handles\[0\]: the transform has an entry that is not a finite"):
        solver.set_constraints(handles=[([1], np.full((3, 4), np.nan))])
    solver.set_constraints(handles=[([1], np.eye(4)[:3].tolist())])  # a 3 x 4 list of lists is a transform


def test_importing_without_numpy_says_to_install_it():
    # `import numpy` fails in this interpreter as it does where numpy is not installed.
    code = "import sys; sys.modules['numpy'] = None; import arap"
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode != 0
    last = run.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: The module arap needs numpy"), run.stderr
    assert "pip install numpy" in last
