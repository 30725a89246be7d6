// The deformed file is the user's file with the vertices moved: OBJ and OFF written back to their own format keep
// every statement, polygon and attribute; stored normals turn with the shape; another format keeps what it can and
// says what it drops.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "arap/mesh_io.h"
#include "arap/solver.h"
#include "cli_support.h"
#include "mesh_io_expectations.h"

namespace arap {
namespace {

namespace fs = std::filesystem;
using test::meshFixture;
using test::readText;
using test::TemporaryFolder;

// Turned normals are compared to R·n computed the same way; only the order of the sums differs.
constexpr double kRotationTolerance = 1e-14;

/// The statements of an OBJ or OFF text: its lines without comments, blank lines and surrounding spaces.
std::vector<std::string> statementsOf(const std::string& text) {
  std::vector<std::string> statements;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    line = line.substr(0, line.find('#'));
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    statements.push_back(line.substr(first, line.find_last_not_of(" \t\r") - first + 1));
  }
  return statements;
}

std::vector<std::string> wordsOf(const std::string& statement) {
  std::istringstream stream(statement);
  std::vector<std::string> words;
  for (std::string word; stream >> word;) words.push_back(word);
  return words;
}

/// A rigid motion of every vertex: the same rotation for each, which is what the solver fits to a rigid motion.
struct RigidMotion {
  Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::RowVector3d t{0.25, -1.5, 3.0};

  Positions apply(const Positions& p) const { return (p * R.transpose()).rowwise() + t; }
  std::vector<Eigen::Matrix3d> rotations(int count) const { return std::vector<Eigen::Matrix3d>(count, R); }
};

/// Reads `fixture`, moves it rigidly, writes it to `output` and returns the moved document.
MeshDocument writeMoved(const std::string& fixture, const fs::path& output, const RigidMotion& motion) {
  MeshDocument document = readMesh(fixture).mesh;
  applyDeformation(document, motion.apply(document.positions), motion.rotations(document.vertexCount()));
  EXPECT_TRUE(writeMesh(output, document).empty()) << "writing back to its own format drops nothing";
  return document;
}

void expectRowNear(const std::vector<std::string>& words, std::size_t first, const Eigen::RowVector3d& expected,
                   const std::string& where) {
  ASSERT_GE(words.size(), first + 3) << where;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::stod(words[first + k]), expected(k), kRotationTolerance) << where;
}

/// Everything but the numbers that move is the same in the document read back.
void expectSameContent(const MeshDocument& expected, const MeshDocument& actual) {
  EXPECT_EQ(actual.positions, expected.positions);  // Bit for bit: written with round-trip precision.
  EXPECT_EQ(actual.faceStarts, expected.faceStarts);
  EXPECT_EQ(actual.cornerVertices, expected.cornerVertices);
  EXPECT_EQ(actual.triangles, expected.triangles);
  EXPECT_EQ(actual.cornerTexCoords, expected.cornerTexCoords);
  EXPECT_EQ(actual.texCoords, expected.texCoords);
  EXPECT_EQ(actual.cornerNormals, expected.cornerNormals);
  EXPECT_EQ(actual.normals, expected.normals);
  EXPECT_EQ(actual.vertexNormals, expected.vertexNormals);
  EXPECT_EQ(actual.vertexColors, expected.vertexColors);
  EXPECT_EQ(actual.vertexTexCoords, expected.vertexTexCoords);
  EXPECT_EQ(actual.faceColors, expected.faceColors);
  EXPECT_EQ(actual.faceMaterials, expected.faceMaterials);
  EXPECT_EQ(actual.groups, expected.groups);
  ASSERT_EQ(actual.materials.size(), expected.materials.size());
  for (std::size_t m = 0; m < expected.materials.size(); ++m) {
    EXPECT_EQ(actual.materials[m].name, expected.materials[m].name);
    EXPECT_EQ(actual.materials[m].diffuse, expected.materials[m].diffuse);
    const fs::path& texture = expected.materials[m].diffuseTexture;
    ASSERT_EQ(actual.materials[m].diffuseTexture.empty(), texture.empty());
    if (texture.empty()) continue;
    EXPECT_EQ(actual.materials[m].diffuseTexture.filename(), texture.filename());
    // The output's library names the texture beside the output: the input's own file, or a copy of it.
    if (fs::exists(texture)) {
      EXPECT_EQ(readText(actual.materials[m].diffuseTexture), readText(texture))
          << "the texture of " << expected.materials[m].name << " resolves to the same image";
    }
  }
}

TEST(RoundTripObj, ComesBackStatementForStatementWithOnlyVerticesAndNormalsMoved) {
  for (const char* name : {"round_trip/textured_quads.obj", "cube_slashes.obj", "cube_quads.obj"}) {
    SCOPED_TRACE(name);
    TemporaryFolder folder;
    const fs::path output = folder.path() / "elsewhere" / "moved.obj";  // Another folder: mtllib must follow.
    fs::create_directories(output.parent_path());
    const RigidMotion motion;
    const MeshDocument original = readMesh(meshFixture(name)).mesh;
    const MeshDocument moved = writeMoved(meshFixture(name), output, motion);

    const auto before = statementsOf(readText(meshFixture(name)));
    const auto after = statementsOf(readText(output));
    ASSERT_EQ(after.size(), before.size());
    int vertex = 0, normal = 0;
    for (std::size_t k = 0; k < before.size(); ++k) {
      const auto was = wordsOf(before[k]), is = wordsOf(after[k]);
      ASSERT_FALSE(is.empty());
      ASSERT_EQ(is[0], was[0]) << "statement " << k << " keeps its place";
      if (was[0] == "v") {
        expectRowNear(is, 1, moved.positions.row(vertex), after[k]);
        EXPECT_EQ(std::vector<std::string>(is.begin() + 4, is.end()),
                  std::vector<std::string>(was.begin() + 4, was.end()))
            << "the colour after the position is kept";
        ++vertex;
      } else if (was[0] == "vn") {
        const Eigen::Vector3d rest(std::stod(was[1]), std::stod(was[2]), std::stod(was[3]));
        const bool used = std::find(original.cornerNormals.begin(), original.cornerNormals.end(), normal) !=
                          original.cornerNormals.end();
        expectRowNear(is, 1, (used ? Eigen::Vector3d(motion.R * rest) : rest).transpose(), after[k]);
        ++normal;
      } else if (was[0] == "mtllib") {
        // The output's own library, beside it and named after it, in place of the input's.
        EXPECT_EQ(is, (std::vector<std::string>{"mtllib", "moved.mtl"}));
        EXPECT_TRUE(fs::is_regular_file(output.parent_path() / "moved.mtl"));
      } else {
        EXPECT_EQ(after[k], before[k]);
      }
    }
    EXPECT_EQ(vertex, original.vertexCount());
    EXPECT_EQ(normal, original.normals.rows());

    const LoadedMesh reread = readMesh(output);
    EXPECT_TRUE(reread.warnings.empty()) << reread.warnings.front();
    expectSameContent(moved, reread.mesh);
  }
}

TEST(RoundTripObj, KeepsCornerAttributesGroupsAndMaterialsAsRead) {
  const MeshDocument cube = readMesh(meshFixture("round_trip/textured_quads.obj")).mesh;
  EXPECT_EQ(cube.faceCount(), 6);
  EXPECT_EQ(cube.triangleCount(), 12);
  EXPECT_EQ(cube.cornerTexCoords,
            (std::vector<int>{0, 3, 2, 1, 0, 1, 2, 3, -1, -1, -1, -1, 0, 1, 2, 3, 0, 1, 2, 3, -1, -1, -1, -1}));
  EXPECT_EQ(cube.cornerNormals,
            (std::vector<int>{0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, -1, -1, -1, -1, 4, 4, 4, 4, -1, -1, -1, -1}));
  EXPECT_EQ(std::vector<int>(cube.cornerVertices.begin() + 16, cube.cornerVertices.begin() + 20),
            (std::vector<int>{2, 3, 7, 6}))
      << "negative indices count back from the last vertex";
  EXPECT_EQ(cube.groups, (std::vector<std::string>{"cube", "bottom_half", "top_half"}));
  ASSERT_EQ(cube.materials.size(), 2u);
  EXPECT_EQ(cube.materials[0].name, "red");
  EXPECT_EQ(cube.materials[0].diffuse, Eigen::Vector3f(1, 0, 0));
  EXPECT_EQ(cube.materials[0].diffuseTexture.filename(), "checker.png") << "options before the file name are skipped";
  EXPECT_EQ(cube.faceMaterials, (std::vector<int>{0, 0, 1, 1, 1, 1}));
  ASSERT_EQ(cube.vertexColors.rows(), 8);
  EXPECT_EQ(cube.vertexColors.row(1), Eigen::RowVector4f(0, 1, 0, 1));
}

TEST(RoundTripOff, ComesBackWithItsHeaderPolygonsAndEveryValueAfterThePositions) {
  for (const char* name : {"round_trip/coloured_quads.off", "round_trip/normals.off", "round_trip/texcoords.off",
                           "cube_quads.off", "cube.off"}) {
    SCOPED_TRACE(name);
    TemporaryFolder folder;
    const fs::path output = folder.path() / "moved.off";
    const RigidMotion motion;
    const MeshDocument original = readMesh(meshFixture(name)).mesh;
    const MeshDocument moved = writeMoved(meshFixture(name), output, motion);

    const auto before = statementsOf(readText(meshFixture(name)));
    const auto after = statementsOf(readText(output));
    const auto header = wordsOf(before[0]);
    EXPECT_EQ(wordsOf(after[0])[0], header[0]) << "the same OFF keyword";
    const bool countsOnKeywordLine = header.size() > 1;
    const std::size_t firstVertex = countsOnKeywordLine ? 1 : 2;
    ASSERT_EQ(after.size(), before.size() + (countsOnKeywordLine ? 1 : 0));
    const std::size_t shift = after.size() - before.size();
    const bool normals = header[0].find('N') != std::string::npos;
    for (int v = 0; v < original.vertexCount(); ++v) {
      const auto was = wordsOf(before[firstVertex + v]), is = wordsOf(after[firstVertex + shift + v]);
      expectRowNear(is, 0, moved.positions.row(v), after[firstVertex + shift + v]);
      const std::size_t tail = normals ? 6 : 3;
      if (normals) {
        const Eigen::Vector3d rest(std::stod(was[3]), std::stod(was[4]), std::stod(was[5]));
        expectRowNear(is, 3, (motion.R * rest).transpose(), "the normal of vertex " + std::to_string(v));
      }
      EXPECT_EQ(std::vector<std::string>(is.begin() + tail, is.end()),
                std::vector<std::string>(was.begin() + tail, was.end()))
          << "colours and texture coordinates after vertex " << v << " are kept";
    }
    for (int f = 0; f < original.faceCount(); ++f) {
      const std::size_t line = firstVertex + original.vertexCount() + f;
      EXPECT_EQ(wordsOf(after[line + shift]), wordsOf(before[line])) << "face " << f;
    }
    expectSameContent(moved, readMesh(output).mesh);
  }
}

TEST(RoundTripOff, ReadsColoursNormalsAndTextureCoordinates) {
  const MeshDocument coloured = readMesh(meshFixture("round_trip/coloured_quads.off")).mesh;
  ASSERT_EQ(coloured.vertexColors.rows(), 8);
  EXPECT_EQ(coloured.vertexColors.row(3), Eigen::RowVector4f(1, 1, 0, 1)) << "0-255 values are scaled to [0, 1]";
  ASSERT_EQ(coloured.faceColors.rows(), 6);
  EXPECT_EQ(coloured.faceColors.row(2), Eigen::RowVector4f(0, 0, 1, 1));
  EXPECT_EQ(coloured.faceSize(0), 4);
  const MeshDocument normals = readMesh(meshFixture("round_trip/normals.off")).mesh;
  ASSERT_EQ(normals.vertexNormals.rows(), 8);
  EXPECT_EQ(normals.vertexNormals.row(6), Eigen::RowVector3d(0.57735, 0.57735, 0.57735));
  const MeshDocument texcoords = readMesh(meshFixture("round_trip/texcoords.off")).mesh;
  ASSERT_EQ(texcoords.vertexTexCoords.rows(), 8);
  EXPECT_EQ(texcoords.vertexTexCoords.row(5), Eigen::RowVector2d(0.75, 0.25));
}

TEST(RoundTrip, WritingWhatWasWrittenGivesTheSameBytes) {
  for (const char* name : {"round_trip/textured_quads.obj", "round_trip/coloured_quads.off", "round_trip/normals.off",
                           "round_trip/texcoords.off", "cube_slashes.obj"}) {
    SCOPED_TRACE(name);
    TemporaryFolder folder;
    const std::string extension = fs::path(name).extension().string();
    const fs::path first = folder.path() / ("first" + extension), second = folder.path() / ("second" + extension);
    writeMoved(meshFixture(name), first, RigidMotion());
    writeMesh(second, readMesh(first).mesh);
    std::string secondText = readText(second);
    if (extension == ".obj") {
      // Each OBJ names its own library, which is the same bytes.
      const auto named = secondText.find("mtllib second.mtl");
      ASSERT_NE(named, std::string::npos);
      secondText.replace(named, std::string("mtllib second.mtl").size(), "mtllib first.mtl");
      EXPECT_EQ(readText(folder.path() / "second.mtl"), readText(folder.path() / "first.mtl"));
    }
    EXPECT_EQ(secondText, readText(first));
  }
}

TEST(Normals, TurnWithTheRotationsTheSolverFitsToTheShape) {
  // Every vertex a handle of one rigid motion: the fitted rotations are that motion's, and the stored normals turn
  // with it; the solver's rotation is the one that maps rest edges onto deformed edges.
  MeshDocument cube = readMesh(meshFixture("round_trip/normals.off")).mesh;
  const RigidMotion motion;
  Constraints constraints;
  HandleGroup group;
  for (int v = 0; v < cube.vertexCount(); ++v) group.vertices.push_back(v);
  group.motion.linear = motion.R;
  group.motion.center = Eigen::Vector3d::Zero();
  group.motion.translation = motion.t.transpose();
  constraints.handles.push_back(group);
  ArapSolver solver(cube.positions, cube.triangles);
  solver.setConstraints(constraints);
  solver.solve();
  const auto rotations = solver.fittedRotations(solver.positions());
  for (const auto& R : rotations) EXPECT_LT((R - motion.R).norm(), 1e-12);
  const Eigen::MatrixX3d rest = cube.vertexNormals;
  applyDeformation(cube, solver.positions(), rotations);
  for (int v = 0; v < cube.vertexCount(); ++v) {
    EXPECT_LT((cube.vertexNormals.row(v).transpose() - motion.R * rest.row(v).transpose()).norm(), 1e-12);
  }
}

TEST(Normals, ASharedCornerNormalTakesTheMeanOfItsVerticesTurns) {
  MeshDocument cube = readMesh(meshFixture("round_trip/textured_quads.obj")).mesh;
  std::vector<Eigen::Matrix3d> rotations(8, Eigen::Matrix3d::Identity());
  // The bottom face's four vertices (0-3) share normal 0 = (0, 0, -1): turn two of them a quarter turn about x.
  const Eigen::Matrix3d quarter = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  rotations[0] = rotations[1] = quarter;
  applyDeformation(cube, cube.positions, rotations);
  const Eigen::Vector3d expected = (Eigen::Vector3d(0, 0, -1) + quarter * Eigen::Vector3d(0, 0, -1)).normalized();
  EXPECT_LT((cube.normals.row(0).transpose() - expected).norm(), 1e-15);
  EXPECT_EQ(cube.normals.row(4), Eigen::RowVector3d(0, 1, 0)) << "the back face's vertices did not turn";
  EXPECT_EQ(cube.normals.row(3), Eigen::RowVector3d(1, 0, 0)) << "a normal no corner uses stays as stored";
}

TEST(Convert, AnObjWrittenAsOffKeepsPolygonsAndColoursAndSaysWhatItDrops) {
  TemporaryFolder folder;
  const MeshDocument cube = readMesh(meshFixture("round_trip/textured_quads.obj")).mesh;
  const auto warnings = writeMesh(folder.path() / "cube.off", cube);
  ASSERT_EQ(warnings.size(), 1u);
  test::expectMentions(warnings[0],
                       {"cube.off", "drops 4 texture coordinates, 6 normals, 2 materials and 3 group names"});
  const MeshDocument off = readMesh(folder.path() / "cube.off").mesh;
  EXPECT_EQ(off.faceStarts, cube.faceStarts);
  EXPECT_EQ(off.cornerVertices, cube.cornerVertices);
  EXPECT_EQ(off.positions, cube.positions);
  EXPECT_EQ(off.vertexColors, cube.vertexColors);
}

TEST(Convert, AnOffWrittenAsObjOrPlyKeepsItsValuesPerVertex) {
  TemporaryFolder folder;
  for (const char* name : {"round_trip/coloured_quads.off", "round_trip/normals.off", "round_trip/texcoords.off"}) {
    SCOPED_TRACE(name);
    const MeshDocument off = readMesh(meshFixture(name)).mesh;
    const auto objWarnings = writeMesh(folder.path() / "converted.obj", off);
    EXPECT_EQ(objWarnings.size(), off.faceColors.rows() > 0 ? 1u : 0u) << "OBJ has no face colours";
    const MeshDocument obj = readMesh(folder.path() / "converted.obj").mesh;
    EXPECT_EQ(obj.faceStarts, off.faceStarts);
    EXPECT_EQ(obj.cornerVertices, off.cornerVertices);
    EXPECT_EQ(obj.positions, off.positions);
    EXPECT_EQ(obj.vertexColors.leftCols(3), off.vertexColors.leftCols(3));
    for (std::size_t c = 0; c < obj.cornerNormals.size(); ++c) {
      EXPECT_EQ(obj.normals.row(obj.cornerNormals[c]), off.vertexNormals.row(off.cornerVertices[c]));
    }
    for (std::size_t c = 0; c < obj.cornerTexCoords.size(); ++c) {
      EXPECT_EQ(obj.texCoords.row(obj.cornerTexCoords[c]), off.vertexTexCoords.row(off.cornerVertices[c]));
    }
    EXPECT_TRUE(writeMesh(folder.path() / "converted.ply", off).empty());
    const MeshDocument ply = readMesh(folder.path() / "converted.ply").mesh;
    EXPECT_EQ(ply.positions, off.positions);
  }
}

/// The cube of round_trip/attributes.ply as a binary PLY in `bigEndian` or little-endian order: float x y z and
/// nx ny nz, uchar colours and a double `quality` per vertex, quads with a colour and an int id, and an edge element.
std::string binaryCubePly(bool bigEndian) {
  const MeshDocument cube = readMesh(meshFixture("round_trip/attributes.ply")).mesh;
  std::string out = std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
                    "property float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
                    "property uchar green\nproperty uchar blue\nproperty double quality\nelement face 6\n"
                    "property list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\n"
                    "property uchar blue\nproperty int custom_id\nelement edge 2\nproperty int vertex1\n"
                    "property int vertex2\nend_header\n";
  const auto put = [&](auto value) {
    char bytes[sizeof(value)];
    std::memcpy(bytes, &value, sizeof(value));
    if (bigEndian) std::reverse(bytes, bytes + sizeof(value));
    out.append(bytes, sizeof(value));
  };
  for (int v = 0; v < 8; ++v) {
    for (int k = 0; k < 3; ++k) put(static_cast<float>(cube.positions(v, k)));
    for (int k = 0; k < 3; ++k) put(static_cast<float>(cube.vertexNormals(v, k)));
    for (int k = 0; k < 3; ++k) put(static_cast<unsigned char>(std::lround(cube.vertexColors(v, k) * 255)));
    put(0.125 * (v + 1));
  }
  for (int f = 0; f < 6; ++f) {
    put(static_cast<unsigned char>(4));
    for (int c = 0; c < 4; ++c) put(static_cast<std::int32_t>(cube.cornerVertices[4 * f + c]));
    for (int k = 0; k < 3; ++k) put(static_cast<unsigned char>(std::lround(cube.faceColors(f, k) * 255)));
    put(static_cast<std::int32_t>(10 + f));
  }
  for (const std::int32_t v : {0, 1, 2, 3}) put(v);
  return out;
}

// A binary vertex of the cube above: 6 floats, 3 bytes of colour, a double.
constexpr std::size_t kBinaryVertexBytes = 6 * 4 + 3 + 8;

TEST(RoundTripPly, AnAsciiFileComesBackWithEveryOtherPropertyAndElementAsItWas) {
  TemporaryFolder folder;
  const std::string name = meshFixture("round_trip/attributes.ply");
  const fs::path output = folder.path() / "moved.ply";
  const RigidMotion motion;
  const MeshDocument moved = writeMoved(name, output, motion);
  const auto before = statementsOf(readText(name)), after = statementsOf(readText(output));
  ASSERT_EQ(after.size(), before.size());
  const std::size_t firstVertex = std::find(before.begin(), before.end(), "end_header") - before.begin() + 1;
  for (std::size_t k = 0; k < before.size(); ++k) {
    if (k < firstVertex || k >= firstVertex + 8) {
      EXPECT_EQ(after[k], before[k]) << "the header, faces and edges are kept";
      continue;
    }
    const int v = static_cast<int>(k - firstVertex);
    const auto was = wordsOf(before[k]), is = wordsOf(after[k]);
    const Eigen::RowVector3f position = moved.positions.row(v).cast<float>();
    for (int c = 0; c < 3; ++c) EXPECT_EQ(std::stof(is[c]), position(c)) << "float x y z of vertex " << v;
    const Eigen::Vector3d rest(std::stod(was[3]), std::stod(was[4]), std::stod(was[5]));
    const Eigen::Vector3d turned = motion.R * rest;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(std::stod(is[3 + c]), turned[c], 1e-7) << "the normal, as float";
    EXPECT_EQ(std::vector<std::string>(is.begin() + 6, is.end()), std::vector<std::string>(was.begin() + 6, was.end()));
  }
  const MeshDocument reread = readMesh(output).mesh;
  EXPECT_EQ(reread.faceStarts, moved.faceStarts);
  EXPECT_EQ(reread.cornerVertices, moved.cornerVertices);
  EXPECT_EQ(reread.vertexColors, moved.vertexColors);
  EXPECT_EQ(reread.faceColors, moved.faceColors);
}

TEST(RoundTripPly, ABinaryFileOfEitherByteOrderChangesOnlyInItsPositionsAndNormals) {
  for (const bool bigEndian : {false, true}) {
    SCOPED_TRACE(bigEndian ? "big-endian" : "little-endian");
    TemporaryFolder folder;
    const fs::path input = folder.path() / "cube.ply", output = folder.path() / "moved.ply";
    const std::string original = binaryCubePly(bigEndian);
    std::ofstream(input, std::ios::binary) << original;
    const MeshDocument read = readMesh(input).mesh;
    EXPECT_EQ(read.faceSize(0), 4);
    EXPECT_EQ(read.vertexColors.row(2), Eigen::RowVector4f(0, 0, 1, 1));

    writeMesh(output, read);
    EXPECT_EQ(readText(output), original) << "unmoved, the file comes back byte for byte";

    const RigidMotion motion;
    const MeshDocument moved = writeMoved(input.string(), output, motion);
    const std::string written = readText(output);
    ASSERT_EQ(written.size(), original.size());
    const std::size_t body = original.find("end_header\n") + 11;
    EXPECT_EQ(written.substr(0, body), original.substr(0, body));
    for (int v = 0; v < 8; ++v) {
      const std::size_t row = body + v * kBinaryVertexBytes;
      EXPECT_EQ(written.substr(row + 24, 11), original.substr(row + 24, 11)) << "colour and quality of vertex " << v;
    }
    const std::size_t faces = body + 8 * kBinaryVertexBytes;
    EXPECT_EQ(written.substr(faces), original.substr(faces)) << "faces and edges are kept";
    const MeshDocument reread = readMesh(output).mesh;
    EXPECT_EQ(reread.positions, moved.positions.cast<float>().cast<double>());
    for (int v = 0; v < 8; ++v) {
      const Eigen::Vector3d turned = motion.R * read.vertexNormals.row(v).transpose();
      EXPECT_LT((reread.vertexNormals.row(v).transpose() - turned).norm(), 1e-6);
    }
  }
}

TEST(RoundTripStl, AsciiAndBinaryStayAsTheyCameWithFacetNormalsRecomputed) {
  TemporaryFolder folder;
  const MeshDocument ascii = readMesh(meshFixture("cube.stl")).mesh;
  // A binary copy, made by converting the ASCII one (a document from elsewhere becomes binary STL).
  MeshDocument converted = fromTriangles(ascii.positions, ascii.triangles);
  writeMesh(folder.path() / "binary.stl", converted);
  ASSERT_EQ(readText(folder.path() / "binary.stl").size(), 84u + 50u * 12u);
  for (const char* name : {"ascii", "binary"}) {
    SCOPED_TRACE(name);
    const std::string input =
        std::string(name) == "ascii" ? meshFixture("cube.stl") : (folder.path() / "binary.stl").string();
    const fs::path output = folder.path() / (std::string(name) + "_moved.stl");
    const RigidMotion motion;
    const MeshDocument moved = writeMoved(input, output, motion);
    const std::string written = readText(output);
    EXPECT_EQ(written.rfind("solid", 0) == 0, std::string(name) == "ascii") << "the same kind of STL";
    const MeshDocument reread = readMesh(output).mesh;
    ASSERT_EQ(reread.triangles, moved.triangles) << "the facets in their order";
    // Binary STL stores floats, and OpenMesh reads ASCII STL as floats too.
    EXPECT_LE((reread.positions - moved.positions).cwiseAbs().maxCoeff(), 1e-6);
    if (std::string(name) == "ascii") {
      // Every facet normal is the unit normal of the moved triangle.
      std::istringstream lines(written);
      int facet = 0;
      for (std::string line; std::getline(lines, line);) {
        const auto words = wordsOf(line);
        if (words.empty() || words[0] != "facet") continue;
        const Eigen::Vector3d a = moved.positions.row(moved.triangles(facet, 0)).transpose();
        const Eigen::Vector3d b = moved.positions.row(moved.triangles(facet, 1)).transpose();
        const Eigen::Vector3d c = moved.positions.row(moved.triangles(facet, 2)).transpose();
        expectRowNear(words, 2, (b - a).cross(c - a).normalized().transpose(), line);
        ++facet;
      }
      EXPECT_EQ(facet, 12);
    }
  }
}

TEST(Convert, AnObjWrittenAsStlSaysItSplitsThePolygons) {
  TemporaryFolder folder;
  const auto warnings =
      writeMesh(folder.path() / "cube.stl", readMesh(meshFixture("round_trip/textured_quads.obj")).mesh);
  ASSERT_EQ(warnings.size(), 1u);
  test::expectMentions(warnings[0], {"6 polygons (split into triangles)", "8 vertex colours", "2 materials"});
  EXPECT_EQ(readMesh(folder.path() / "cube.stl").mesh.triangleCount(), 12);
}

TEST(RoundTripShared, SpotKeepsItsTextureMappingQuadsAndMaterialFromAnotherFolder) {
  for (const char* name : {"spot_textured.obj", "spot_quadrangulated.obj", "spot.obj"}) {
    ARAP_REQUIRE_SHARED_MESH(path, name);
    SCOPED_TRACE(name);
    TemporaryFolder folder;
    const RigidMotion motion;
    const MeshDocument moved = writeMoved(path, folder.path() / name, motion);
    EXPECT_EQ(moved.texCoords.rows(), 3225);
    const LoadedMesh reread = readMesh(folder.path() / name);
    EXPECT_TRUE(reread.warnings.empty()) << reread.warnings.front();
    expectSameContent(moved, reread.mesh);
    if (!moved.materials.empty()) {
      EXPECT_TRUE(fs::exists(reread.mesh.materials[0].diffuseTexture)) << "the texture is found from the output";
    }
  }
}

}  // namespace
}  // namespace arap
