// Runs every refused and every warned fixture of the bad-input corpus (tests/data) through `arap deform` as a user
// would, one CTest test per fixture.
//
// A refusal is exit 2 with one sentence on stderr that names the file and, where the problem has one, its line or
// id; it creates no output and leaves an existing one byte for byte as it was. A warning is exit 0, a result with
// no NaN and the warning's text.
//
// Not every case of the corpus applies to every format. OBJ and STL declare no counts, so counts that lie and huge
// declared counts are OFF and PLY cases (and the triangle count of a binary STL); OBJ has no header to end after;
// STL has no indices (out of range, negative) and no vertex list (unreferenced vertices); a truncated OBJ ends in
// a partial statement.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "arap/mesh_io.h"
#include "cli_support.h"
#include "test_support.h"

namespace arap {
namespace {

namespace fs = std::filesystem;

/// How a refused mesh case is laid out before the run.
enum class Setup {
  kFixture,            ///< The file as it is in tests/data.
  kDirectory,          ///< A directory with the fixture's name, in the test's folder.
  kWithoutPermission,  ///< A copy of meshes/cube.<ext> with no permission bits, in the test's folder.
};

/// One refused input: the command's files, the file the message must name and the place it must give.
struct Refusal {
  std::string label;  ///< The test's name.
  std::string mesh;   ///< Under tests/data.
  std::string scene;  ///< Under tests/data; empty for a trivial scene (or for sel/def).
  std::string dmat;   ///< Under tests/data; a scene written into the test's folder takes its groups from it.
  std::string sel, def;  ///< Under tests/data; survey constraints instead of a scene.
  std::string named;  ///< The file name the message must contain.
  std::string place;  ///< "line 16", "vertex 8", "handles[0].vertices[1]"...; empty when the problem has no place.
  Setup setup = Setup::kFixture;
};

/// One accepted input with a warning (or notice): the mesh and the text the run must print. Default settings.
struct Warning {
  std::string label;
  std::string mesh;  ///< Under tests/data.
  std::string text;  ///< Printed on stderr or stdout.
};

const char* const kCube = "meshes/cube.off";
const char* const kOctahedron = "meshes/octahedron.off";  // 6 vertices, as the six-entry .sel fixtures

/// A gtest name from a fixture path: "meshes/index_out_of_range.off" gives "index_out_of_range_off".
std::string labelOf(const std::string& path) {
  std::string label = fs::path(path).filename().string();
  for (char& c : label) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return label;
}

std::string fileName(const std::string& path) { return fs::path(path).filename().string(); }

Refusal refusedMesh(const std::string& mesh, const std::string& place) {
  return {labelOf(mesh), mesh, "", "", "", "", fileName(mesh), place};
}

Refusal unusableMesh(const std::string& mesh, Setup setup) {
  const char* what = setup == Setup::kDirectory ? "directory_" : "unreadable_";
  return {what + labelOf(mesh), mesh, "", "", "", "", fileName(mesh), "", setup};
}

Refusal refusedScene(const std::string& scene, const std::string& place, const std::string& mesh = kCube) {
  return {labelOf(scene), mesh, scene, "", "", "", fileName(scene), place};
}

Refusal refusedDmat(const std::string& dmat, const std::string& place, const std::string& mesh = kCube) {
  return {labelOf(dmat), mesh, "", dmat, "", "", fileName(dmat), place};
}

Refusal refusedSurvey(const std::string& sel, const std::string& def, const std::string& named,
                      const std::string& place) {
  return {labelOf(named), kOctahedron, "", "", sel, def, fileName(named), place};
}

const std::vector<Refusal> kRefusals = {
    // Missing, empty, unreadable, a directory, not the format, junk bytes, header only.
    refusedMesh("meshes/does_not_exist.off", ""),
    refusedMesh("meshes/does_not_exist.obj", ""),
    refusedMesh("meshes/does_not_exist.ply", ""),
    refusedMesh("meshes/does_not_exist.stl", ""),
    unusableMesh("meshes/cube.off", Setup::kDirectory),
    unusableMesh("meshes/cube.obj", Setup::kDirectory),
    unusableMesh("meshes/cube.ply", Setup::kDirectory),
    unusableMesh("meshes/cube.stl", Setup::kDirectory),
    unusableMesh("meshes/cube.off", Setup::kWithoutPermission),
    unusableMesh("meshes/cube.obj", Setup::kWithoutPermission),
    unusableMesh("meshes/cube.ply", Setup::kWithoutPermission),
    unusableMesh("meshes/cube.stl", Setup::kWithoutPermission),
    refusedMesh("meshes/cube.xyz", ""),
    refusedMesh("meshes/empty.off", ""),
    refusedMesh("meshes/empty.obj", ""),
    refusedMesh("meshes/empty.ply", ""),
    refusedMesh("meshes/empty.stl", ""),
    refusedMesh("meshes/only_comments.off", ""),
    refusedMesh("meshes/header_only.off", "line 2"),
    refusedMesh("meshes/header_only.ply", "line 9"),
    refusedMesh("meshes/header_only.stl", ""),
    refusedMesh("meshes/not_off.off", "line 1"),
    refusedMesh("meshes/not_obj.obj", "line 1"),
    refusedMesh("meshes/not_ply.ply", ""),
    refusedMesh("meshes/junk.off", "line 1"),
    refusedMesh("meshes/junk.obj", "line 1"),
    refusedMesh("meshes/junk.ply", ""),
    refusedMesh("meshes/junk.stl", "3157781632 triangles"),
    refusedMesh("meshes/binary_junk.ply", ""),
    refusedMesh("meshes/binary.off", "line 1"),
    refusedMesh("meshes/four_off.off", "line 1"),
    refusedMesh("meshes/n_off.off", "line 1"),
    // Truncated files and counts that lie either way.
    refusedMesh("meshes/truncated.off", "line 8"),
    refusedMesh("meshes/truncated.obj", "line 17"),
    refusedMesh("meshes/truncated.ply", "line 17"),
    refusedMesh("meshes/truncated.stl", "line 46"),
    refusedMesh("meshes/truncated_binary.stl", "12 triangles"),
    refusedMesh("meshes/bad_counts.off", "line 2"),
    refusedMesh("meshes/too_few_vertices_declared.off", "line 9"),
    refusedMesh("meshes/too_many_vertices_declared.off", "line 11"),
    refusedMesh("meshes/too_few_faces_declared.off", "line 21"),
    refusedMesh("meshes/too_many_faces_declared.off", "line 22"),
    refusedMesh("meshes/too_few_vertices_declared.ply", "line 16"),
    refusedMesh("meshes/too_many_vertices_declared.ply", "line 19"),
    refusedMesh("meshes/too_few_faces_declared.ply", "line 28"),
    refusedMesh("meshes/too_many_faces_declared.ply", "line 29"),
    refusedMesh("meshes/too_few_triangles_declared.stl", "10 triangles"),
    refusedMesh("meshes/huge_counts.off", "line 3"),
    refusedMesh("meshes/huge_counts_beyond_int.off", "line 2"),
    refusedMesh("meshes/huge_counts.ply", "line 10"),
    refusedMesh("meshes/huge_counts.stl", "4294967295 triangles"),
    // Indices out of range, negative or not whole; faces with too few or repeated vertices; no faces.
    refusedMesh("meshes/index_out_of_range.off", "line 16"),
    refusedMesh("meshes/index_out_of_range.obj", "line 16"),
    refusedMesh("meshes/index_out_of_range.ply", "line 23"),
    refusedMesh("meshes/negative_index.off", "line 14"),
    refusedMesh("meshes/negative_out_of_range.obj", "line 3"),
    refusedMesh("meshes/negative_index.ply", "line 21"),
    refusedMesh("meshes/zero_index.obj", "line 16"),
    refusedMesh("meshes/non_integer_index.off", "line 14"),
    refusedMesh("meshes/bad_face_vertex.obj", "line 16"),
    refusedMesh("meshes/face_with_two_vertices.off", "line 15"),
    refusedMesh("meshes/face_with_two_vertices.obj", "line 16"),
    refusedMesh("meshes/face_lists_too_few_indices.off", "line 15"),
    refusedMesh("meshes/repeated_vertex.off", "line 15"),
    refusedMesh("meshes/repeated_vertex.obj", "line 16"),
    refusedMesh("meshes/no_faces.off", ""),
    refusedMesh("meshes/no_faces.obj", ""),
    refusedMesh("meshes/no_faces.ply", ""),
    // Coordinates that are not finite numbers.
    refusedMesh("meshes/nan_coordinate.off", "line 5"),
    refusedMesh("meshes/inf_coordinate.off", "line 5"),
    refusedMesh("meshes/overflow_coordinate.off", "line 5"),
    refusedMesh("meshes/garbage_coordinate.off", "line 5"),
    refusedMesh("meshes/two_coordinates.off", "line 5"),
    refusedMesh("meshes/nan_coordinate.obj", "line 5"),
    refusedMesh("meshes/inf_coordinate.obj", "line 5"),
    refusedMesh("meshes/overflow_coordinate.obj", "line 5"),
    refusedMesh("meshes/garbage_coordinate.obj", "line 5"),
    refusedMesh("meshes/short_vertex.obj", "line 5"),
    refusedMesh("meshes/nan_coordinate.ply", "line 12"),
    refusedMesh("meshes/inf_coordinate.ply", "line 12"),
    refusedMesh("meshes/garbage_coordinate.ply", "line 12"),
    refusedMesh("meshes/nan_coordinate.stl", "line 11"),
    refusedMesh("meshes/garbage_coordinate.stl", "line 11"),
    refusedMesh("meshes/nan_coordinate_binary.stl", "vertex 0"),
    // Attributes the output keeps, refused when they are not what their statement says.
    refusedMesh("meshes/garbage_texcoord.obj", "line 10"),
    refusedMesh("meshes/normal_index_out_of_range.obj", "line 11"),
    refusedMesh("meshes/noff_without_normals.off", "line 3"),
    refusedMesh("meshes/no_x_property.ply", "line 3"),
    refusedMesh("meshes/truncated_binary.ply", "face 5"),
    // Non-manifold edges and vertices, inconsistent orientation, duplicate faces.
    refusedMesh("meshes/nonmanifold_edge.off", "line 8"),
    refusedMesh("meshes/nonmanifold_edge.obj", "line 6"),
    refusedMesh("meshes/nonmanifold_edge.ply", "vertices 0 and 1"),
    refusedMesh("meshes/nonmanifold_edge.stl", "vertices 0 and 1"),
    refusedMesh("meshes/nonmanifold_vertex.off", "line 9"),
    refusedMesh("meshes/nonmanifold_vertex.obj", "line 8"),
    refusedMesh("meshes/nonmanifold_vertex.ply", "vertex 0"),
    refusedMesh("meshes/nonmanifold_vertex.stl", "vertex 0"),
    refusedMesh("meshes/inconsistent_orientation.off", "line 8"),
    refusedMesh("meshes/inconsistent_orientation.obj", "line 6"),
    refusedMesh("meshes/inconsistent_orientation.ply", "face 1"),
    refusedMesh("meshes/inconsistent_orientation.stl", "face 1"),
    refusedMesh("meshes/duplicate_faces.off", "line 23"),
    refusedMesh("meshes/duplicate_reversed_face.off", "line 7"),
    refusedMesh("meshes/duplicate_faces.obj", "line 22"),
    refusedMesh("meshes/duplicate_faces.ply", "face 12"),
    refusedMesh("meshes/duplicate_faces.stl", "face 12"),
    // Scenes: not JSON, unknown keys, wrong types, bad ids, bad groups, non-finite or degenerate motions.
    refusedScene("scenes/no_such_scene.json", ""),
    refusedScene("scenes/empty.json", "line 1"),
    refusedScene("scenes/not_json.json", "line 1"),
    refusedScene("scenes/malformed.json", "line 2"),
    refusedScene("scenes/not_object.json", "top level"),
    refusedScene("scenes/duplicate_key.json", "handles[0]"),
    refusedScene("scenes/unknown_top_key.json", "top level"),
    refusedScene("scenes/unknown_handle_key.json", "handles[0]"),
    refusedScene("scenes/unknown_key_rotate.json", "handles[1].rotate"),
    refusedScene("scenes/unknown_solver_key.json", "solver"),
    refusedScene("scenes/mesh_not_string.json", "mesh"),
    refusedScene("scenes/handles_not_array.json", "handles"),
    refusedScene("scenes/string_id.json", "fixed[1]"),
    refusedScene("scenes/non_integer_id.json", "handles[0].vertices[1]"),
    refusedScene("scenes/string_tolerance.json", "solver.tolerance"),
    refusedScene("scenes/translate_wrong_size.json", "handles[0].translate"),
    refusedScene("scenes/matrix_two_rows.json", "handles[0].matrix"),
    refusedScene("scenes/fractional_iterations.json", "solver.max_iterations"),
    refusedScene("scenes/negative_iterations.json", "solver.max_iterations"),
    refusedScene("scenes/negative_tolerance.json", "solver.tolerance"),
    refusedScene("scenes/unknown_backend.json", "solver.backend"),
    refusedScene("scenes/unknown_weights.json", "solver.weights"),
    refusedScene("scenes/unknown_energy.json", "solver.energy"),
    refusedScene("scenes/negative_id.json", "fixed[1]"),
    refusedScene("scenes/huge_id.json", "fixed[1]"),
    refusedScene("scenes/id_out_of_range.json", "vertex 8"),
    refusedScene("scenes/duplicate_id.json", "fixed[2]"),
    refusedScene("scenes/stable_and_handle.json", "vertex 1"),
    refusedScene("scenes/vertex_in_two_handles.json", "vertex 2"),
    refusedScene("scenes/empty_vertices.json", "handles[0].vertices"),
    refusedScene("scenes/handle_without_vertices.json", "handles[0]"),
    refusedScene("scenes/vertices_and_group.json", "handles[0]"),
    refusedScene("scenes/non_finite.json", "handles[0].translate[0]"),
    refusedScene("scenes/non_finite_matrix.json", "handles[0].matrix[1][1]"),
    refusedScene("scenes/non_finite_degrees.json", "handles[0].rotate.degrees"),
    refusedScene("scenes/zero_axis.json", "handles[0].rotate.axis"),
    refusedScene("scenes/missing_degrees.json", "handles[0].rotate"),
    refusedScene("scenes/rotate_and_matrix.json", "handles[0]"),
    refusedScene("scenes/center_without_matrix.json", "handles[0].center"),
    refusedScene("scenes/fixed_positions_wrong_length.json", "fixed_positions"),
    refusedScene("scenes/fixed_positions_with_selection.json", "fixed_positions"),
    refusedScene("scenes/start_positions_wrong_length.json", "handles[0].start_positions"),
    refusedScene("scenes/group_without_selection.json", "handles[0].group"),
    refusedScene("scenes/group_not_in_selection.json", "handles[0].group"),
    refusedScene("scenes/group_twice.json", "handles[1].group"),
    refusedScene("scenes/missing_selection.json", "selection"),
    refusedScene("scenes/broken_selection.json", "line 4"),
    // The eight-entry selection on the six vertices of the octahedron.
    refusedScene("scenes/selection_groups.json", "selection", kOctahedron),
    // .dmat selections, read through a scene's "selection" key.
    refusedDmat("selections/no_such_file.dmat", ""),
    refusedDmat("selections/bad_header.dmat", "line 1"),
    refusedDmat("selections/binary.dmat", "line 1"),
    refusedDmat("selections/two_columns.dmat", "line 1"),
    refusedDmat("selections/too_few_values.dmat", "line 5"),
    refusedDmat("selections/too_many_values.dmat", "line 5"),
    refusedDmat("selections/below_minus_one.dmat", "line 4"),
    refusedDmat("selections/non_integer.dmat", "line 4"),
    refusedDmat("selections/word_value.dmat", "line 3"),
    // .sel and .def, on the six vertices of the octahedron.
    refusedSurvey("selections/no_such_file.sel", "selections/quarter_turn.def", "no_such_file.sel", ""),
    refusedSurvey("selections/five_entries.sel", "selections/quarter_turn.def", "five_entries.sel", "line 6"),
    refusedSurvey("selections/seven_entries.sel", "selections/quarter_turn.def", "seven_entries.sel", "line 8"),
    refusedSurvey("selections/status_three.sel", "selections/quarter_turn.def", "status_three.sel", "line 5"),
    refusedSurvey("selections/negative_status.sel", "selections/quarter_turn.def", "negative_status.sel", "line 3"),
    refusedSurvey("selections/word_status.sel", "selections/quarter_turn.def", "word_status.sel", "line 5"),
    refusedSurvey("selections/fractional_status.sel", "selections/quarter_turn.def", "fractional_status.sel",
                  "line 5"),
    refusedSurvey("selections/no_handle.sel", "selections/quarter_turn.def", "no_handle.sel", ""),
    refusedSurvey("selections/six.sel", "selections/no_such_file.def", "no_such_file.def", ""),
    refusedSurvey("selections/six.sel", "selections/fifteen_numbers.def", "fifteen_numbers.def", "line 5"),
    refusedSurvey("selections/six.sel", "selections/seventeen_numbers.def", "seventeen_numbers.def", "line 6"),
    refusedSurvey("selections/six.sel", "selections/nan_entry.def", "nan_entry.def", "line 3"),
    refusedSurvey("selections/six.sel", "selections/word_entry.def", "word_entry.def", "line 4"),
    refusedSurvey("selections/six.sel", "selections/projective_row.def", "projective_row.def", "line 5"),
};

const std::vector<Warning> kWarnings = {
    {"zero_area_face_off", "meshes/zero_area_face.off", "1 of 2 triangles have zero area"},
    {"zero_area_face_obj", "meshes/zero_area_face.obj", "1 of 2 triangles have zero area"},
    {"zero_area_face_ply", "meshes/zero_area_face.ply", "1 of 2 triangles have zero area"},
    {"zero_area_face_stl", "meshes/zero_area_face.stl", "1 of 2 triangles have zero area"},
    {"unreferenced_vertex_off", "meshes/unreferenced_vertex.off", "1 of 9 vertices are not used by any face"},
    {"unreferenced_vertex_obj", "meshes/unreferenced_vertex.obj", "1 of 9 vertices are not used by any face"},
    {"unreferenced_vertex_ply", "meshes/unreferenced_vertex.ply", "1 of 9 vertices are not used by any face"},
    {"two_components_off", "meshes/two_components.off", "2 connected components"},
    {"two_components_obj", "meshes/two_components.obj", "2 connected components"},
    {"two_components_ply", "meshes/two_components.ply", "2 connected components"},
    {"two_components_stl", "meshes/two_components.stl", "2 connected components"},
    {"cube_quads_off", "meshes/cube_quads.off", "6 polygons with more than 3 vertices are split"},
    {"cube_quads_obj", "meshes/cube_quads.obj", "6 polygons with more than 3 vertices are split"},
    {"cube_quads_ply", "meshes/cube_quads.ply", "6 polygons with more than 3 vertices are split"},
};

void PrintTo(const Refusal& refusal, std::ostream* out) { *out << refusal.label; }
void PrintTo(const Warning& warning, std::ostream* out) { *out << warning.label; }

/// Fixes vertex 0 and moves vertex 1 a little: valid on every fixture mesh, which has at least two vertices.
const char* const kTrivialScene = R"({ "fixed": [0], "handles": [ { "vertices": [1], "translate": [0, 0, 0.1] } ] })";

using test::readText;
using test::RunResult;

std::string quoted(const fs::path& path) { return "\"" + path.string() + "\""; }

/// True when `message` contains `place` not followed by a digit (so that "line 1" does not match "line 16").
bool mentionsPlace(const std::string& message, const std::string& place) {
  for (auto at = message.find(place); at != std::string::npos; at = message.find(place, at + 1)) {
    const auto end = at + place.size();
    if (end == message.size() || !std::isdigit(static_cast<unsigned char>(message[end]))) return true;
  }
  return false;
}

/// Exactly one line that starts with "arap: " and ends with a full stop, with no second sentence in it.
void expectOneSentence(const std::string& err) {
  ASSERT_FALSE(err.empty()) << "nothing on stderr";
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << err;
  ASSERT_EQ(err.back(), '\n') << err;
  const std::string line = err.substr(0, err.size() - 1);
  EXPECT_EQ(line.rfind("arap: ", 0), 0u) << err;
  EXPECT_EQ(line.back(), '.') << "a full stop at the end: " << err;
  for (auto at = line.find(". "); at != std::string::npos; at = line.find(". ", at + 1)) {
    EXPECT_FALSE(at + 2 < line.size() && std::isupper(static_cast<unsigned char>(line[at + 2])))
        << "a second sentence: " << err;
  }
}

fs::path dataPath(const std::string& name) { return test::fixturePath(name); }

/// A fresh folder per test, removed afterwards; runs `arap` with its output and error streams in files there.
template <typename Case>
class CorpusTest : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char& c : name) {
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    folder_ = fs::temp_directory_path() / ("arap_corpus_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(folder_, ignored);
  }

  RunResult run(const std::string& arguments) const {
    return test::runArap(folder_, arguments);
  }
  fs::path path(const std::string& name) const { return folder_ / name; }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }

  fs::path folder_;
};

class RefusedInput : public CorpusTest<Refusal> {
 protected:
  /// The mesh argument: the fixture, or the directory or locked copy that the case's setup makes of it.
  fs::path meshFor(const Refusal& refusal) const {
    if (refusal.setup == Setup::kFixture) return dataPath(refusal.mesh);
    const fs::path made = path(fileName(refusal.mesh));
    if (refusal.setup == Setup::kDirectory) {
      fs::create_directories(made);
    } else {
      fs::copy_file(dataPath(refusal.mesh), made);
      fs::permissions(made, fs::perms::none);
    }
    return made;
  }

  /// The constraint options: the case's scene or .sel/.def, or a scene written here (trivial, or on its .dmat).
  std::string constraintsFor(const Refusal& refusal) const {
    if (!refusal.sel.empty()) {
      return "--sel " + quoted(dataPath(refusal.sel)) + " --def " + quoted(dataPath(refusal.def));
    }
    if (!refusal.scene.empty()) return "--scene " + quoted(dataPath(refusal.scene));
    write("scene.json", refusal.dmat.empty()
                            ? std::string(kTrivialScene)
                            : R"({ "selection": ")" + dataPath(refusal.dmat).generic_string() +
                                  R"(", "handles": [ { "group": 0, "translate": [0, 0, 0.1] } ] })");
    return "--scene " + quoted(path("scene.json"));
  }
};

// -q keeps the progress lines off stderr, so that what is left there is the refusal alone.
TEST_P(RefusedInput, ExitsWithTwoAndOneSentenceNamingTheFileAndPlaceAndWritesNothing) {
  const Refusal& refusal = GetParam();
  const fs::path mesh = meshFor(refusal);
  if (refusal.setup == Setup::kWithoutPermission && std::ifstream(mesh).good()) {
    GTEST_SKIP() << "running with permission to read any file, so a locked file cannot be tested.";
  }
  const std::string arguments =
      "deform " + quoted(mesh) + " " + constraintsFor(refusal) + " -o " + quoted(path("out.off")) + " -q";

  const RunResult result = run(arguments);
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(result.out, "");
  expectOneSentence(result.err);
  EXPECT_NE(result.err.find(refusal.named), std::string::npos) << "expected the file name in: " << result.err;
  if (!refusal.place.empty()) {
    EXPECT_TRUE(mentionsPlace(result.err, refusal.place)) << "expected '" << refusal.place << "' in: " << result.err;
  }
  EXPECT_FALSE(fs::exists(path("out.off")));

  const std::string previous = "OFF\nthe previous result, which a refusal leaves as it is\n";
  write("out.off", previous);
  EXPECT_EQ(run(arguments).exitCode, 2);
  EXPECT_EQ(readText(path("out.off")), previous);
  for (const auto& entry : fs::directory_iterator(folder_)) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "out.off" || name == "stdout.txt" || name == "stderr.txt" || name == "scene.json" ||
                name == fileName(refusal.mesh))
        << "left behind: " << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, RefusedInput, ::testing::ValuesIn(kRefusals),
                         [](const ::testing::TestParamInfo<Refusal>& param) { return param.param.label; });

class WarnedInput : public CorpusTest<Warning> {};

TEST_P(WarnedInput, ExitsWithZeroWritesAFiniteResultAndSaysWhy) {
  const Warning& warning = GetParam();
  write("scene.json", kTrivialScene);
  const RunResult result = run("deform " + quoted(dataPath(warning.mesh)) + " --scene " + quoted(path("scene.json")) +
                               " -o " + quoted(path("out.off")));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::string said = result.err + result.out;
  EXPECT_NE(said.find(fileName(warning.mesh) + ": "), std::string::npos) << said;
  EXPECT_NE(said.find(warning.text), std::string::npos) << said;

  const Positions rest = readMesh(dataPath(warning.mesh)).mesh.positions;
  const Positions after = readMesh(path("out.off")).mesh.positions;
  ASSERT_EQ(after.rows(), rest.rows());
  EXPECT_TRUE(after.allFinite());
  EXPECT_EQ(after.row(0), rest.row(0)) << "the fixed vertex";
  EXPECT_EQ(after.row(1), rest.row(1) + Eigen::RowVector3d(0, 0, 0.1)) << "the handle vertex";
}

INSTANTIATE_TEST_SUITE_P(Corpus, WarnedInput, ::testing::ValuesIn(kWarnings),
                         [](const ::testing::TestParamInfo<Warning>& param) { return param.param.label; });

}  // namespace
}  // namespace arap
