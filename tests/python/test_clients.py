"""The meshes `arap deform` writes open whole in the programs people use: the textured Spot (../shared/data/meshes)
written as OBJ, PLY, OFF and STL, in another folder than the input and in the input's own folder, opened with trimesh
(and with MeshLab's pymeshlab when it is installed): every face, and for OBJ and PLY the texture coordinates of every
corner and the texture image itself, not a stand-in. .ci/python.sh installs trimesh, pillow and pymeshlab; without
trimesh, or without the shared meshes, the tests skip and say why."""

import os
import shutil
import subprocess

import pytest

trimesh = pytest.importorskip("trimesh", reason="trimesh is not installed (.ci/python.sh installs it)")
Image = pytest.importorskip("PIL.Image", reason="pillow is not installed (.ci/python.sh installs it)")
import numpy as np  # noqa: E402  (trimesh needs it: present when trimesh is)

EXECUTABLE = os.environ.get("ARAP_EXECUTABLE", "arap")
SHARED = os.environ.get(
    "ARAP_SHARED_MESHES", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "data",
                                       "meshes"))
SPOT = os.path.join(SHARED, "spot_textured.obj")
TEXTURE = os.path.join(SHARED, "spot_texture.png")

pytestmark = pytest.mark.skipif(not os.path.isfile(SPOT), reason=f"{SPOT} is absent; skipping the client tests.")

# Texture coordinates written as PLY floats come back within float precision of the OBJ's.
UV_TOLERANCE = 1e-6
# A few vertices of the head lifted, the rest held: a real deformation, which leaves the texture mapping as it was.
SCENE = '{"fixed": [0, 1, 2, 3, 4, 5], "handles": [{"vertices": [100, 101, 102], "translate": [0, 0.02, 0]}]}'


def deform(output, source=SPOT):
    scene = os.path.join(os.path.dirname(output), "lift.json")
    with open(scene, "w") as file:
        file.write(SCENE)
    subprocess.run([EXECUTABLE, "deform", str(source), "--scene", scene, "-o", str(output), "--quiet"], check=True,
                   capture_output=True)
    return output


def load(path):
    return trimesh.load(str(path), process=False, force="mesh")


def corner_uvs(mesh):
    """The texture coordinates of each face's corners (#F by 3 by 2), however the loader split the vertices."""
    return np.asarray(mesh.visual.uv)[np.asarray(mesh.faces)]


def texture_pixels():
    return np.asarray(Image.open(TEXTURE).convert("RGB"))


@pytest.fixture(scope="module")
def spot():
    return load(SPOT)


@pytest.fixture(scope="module", params=["elsewhere", "beside the input"])
def written(request, tmp_path_factory):
    """Spot deformed and written in every format into a folder of its own, or into a copy of the input's folder."""
    folder = tmp_path_factory.mktemp("clients")
    source = SPOT
    if request.param == "beside the input":
        for name in ("spot_textured.obj", "spot.mtl", "spot_texture.png"):
            shutil.copy(os.path.join(SHARED, name), folder / name)
        source = folder / "spot_textured.obj"
    out = folder / "out" if request.param == "elsewhere" else folder
    out.mkdir(exist_ok=True)
    paths = {extension: deform(out / f"spot_def.{extension}", source) for extension in ("obj", "ply", "off", "stl")}
    if request.param == "beside the input":
        assert open(folder / "spot.mtl", "rb").read() == open(os.path.join(SHARED, "spot.mtl"), "rb").read()
    return paths


@pytest.mark.parametrize("extension", ["obj", "ply", "off", "stl"])
def test_trimesh_opens_every_face(written, spot, extension):
    mesh = load(written[extension])
    assert len(mesh.faces) == len(spot.faces)


@pytest.mark.parametrize("extension", ["obj", "ply"])
def test_trimesh_finds_the_texture_coordinates_and_the_image(written, spot, extension):
    mesh = load(written[extension])
    assert isinstance(mesh.visual, trimesh.visual.TextureVisuals)
    assert mesh.visual.uv is not None
    np.testing.assert_allclose(corner_uvs(mesh), corner_uvs(spot), rtol=0, atol=UV_TOLERANCE)
    image = mesh.visual.material.image
    assert image is not None, f"{written[extension]}: trimesh found no texture image"
    expected = texture_pixels()
    assert image.size == (expected.shape[1], expected.shape[0])
    assert np.array_equal(np.asarray(image.convert("RGB")), expected), "the image is the texture, not a stand-in"


def test_the_obj_names_its_own_library_beside_it(written):
    obj = written["obj"]
    lines = open(obj).read().splitlines()
    assert "mtllib spot_def.mtl" in lines
    library = open(obj.with_suffix(".mtl")).read()
    assert "map_Kd spot_texture.png" in library.splitlines()
    assert ".." not in library


@pytest.mark.parametrize("extension", ["obj", "ply"])
def test_meshlab_finds_the_texture_coordinates_and_the_image(written, spot, extension, tmp_path):
    pymeshlab = pytest.importorskip("pymeshlab", reason="pymeshlab is not installed (.ci/python.sh installs it)")
    meshes = pymeshlab.MeshSet()
    meshes.load_new_mesh(str(written[extension]))
    mesh = meshes.current_mesh()
    assert mesh.face_number() == len(spot.faces)
    assert mesh.has_wedge_tex_coord()
    wedges = mesh.wedge_tex_coord_matrix().reshape(-1, 3, 2)
    np.testing.assert_allclose(wedges, corner_uvs(spot), rtol=0, atol=UV_TOLERANCE)
    # MeshLab puts a 'dummy.png' of the same size in place of a texture it cannot find: compare names and pixels.
    textures = mesh.textures()
    assert list(textures) == ["spot_texture.png"]
    saved = tmp_path / "loaded.png"
    textures["spot_texture.png"].save(str(saved))
    assert np.array_equal(np.asarray(Image.open(saved).convert("RGB")), texture_pixels())
