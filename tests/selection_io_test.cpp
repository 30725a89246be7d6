#include "arap/selection_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "test_support.h"

namespace {

using arap::InputError;
using arap::test::fixturePath;
using arap::test::inputErrorOf;

/// The survey .def files print 6 decimals, and SOURCES.md measured the laplacian files' handles at M·p to 5e-6.
constexpr double kSurveyPrintedPrecision = 1e-5;

std::string selectionFixture(const std::string& name) { return fixturePath("selections/" + name); }

/// The rest positions of a mesh file, #V by 3, through the project's reader.
arap::Positions readPositions(const std::string& path) { return arap::readMesh(path).mesh.positions; }

std::map<int, int> countValues(const std::vector<int>& values) {
  std::map<int, int> counts;
  for (const int value : values) ++counts[value];
  return counts;
}

TEST(ReadSurveyConstraints, SplitsStatusesIntoStableVerticesAndOneHandleMovedByTheMatrix) {
  const auto constraints =
      arap::readSurveyConstraints(selectionFixture("six.sel"), selectionFixture("quarter_turn.def"), 6);
  EXPECT_EQ(constraints.stable, (std::vector<int>{0, 1}));
  ASSERT_EQ(constraints.handles.size(), 1u);
  EXPECT_EQ(constraints.handles[0].vertices, (std::vector<int>{4, 5}));
  // M·[p; 1] for p = (1, 2, 3) with M = [[0 -1 0 1], [1 0 0 2], [0 0 1 3], [0 0 0 1]] is (-1, 3, 6).
  arap::Positions rest = arap::Positions::Zero(6, 3);
  rest.row(4) << 1, 2, 3;
  const arap::Positions targets = constraints.targets(rest);  // rows in order 0, 1, 4, 5
  EXPECT_NEAR(targets(2, 0), -1, 1e-15);
  EXPECT_NEAR(targets(2, 1), 3, 1e-15);
  EXPECT_NEAR(targets(2, 2), 6, 1e-15);
  EXPECT_NO_THROW(constraints.validate(6, "six.sel"));
}

TEST(ReadSurveyConstraints, AcceptsCrlfBlankLinesCommentsAndSeveralValuesOnALine) {
  const auto constraints =
      arap::readSurveyConstraints(selectionFixture("six_crlf.sel"), selectionFixture("crlf.def"), 6);
  EXPECT_EQ(constraints.stable, (std::vector<int>{0, 3}));
  ASSERT_EQ(constraints.handles.size(), 1u);
  EXPECT_EQ(constraints.handles[0].vertices, (std::vector<int>{2, 5}));
  EXPECT_TRUE(constraints.handles[0].motion.linear.isIdentity(0));
  EXPECT_EQ(constraints.handles[0].motion.translation, Eigen::Vector3d(0, 0, 0.5));
}

TEST(ReadSurveyConstraints, RefusesEachBrokenFileNamingTheFileAndTheLine) {
  // Each case: the .sel, the .def, which of the two the message must name, and the place and problem it must state.
  struct Case {
    std::string sel, def;
    bool aboutDef;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"five_entries.sel", "quarter_turn.def", false, "line 6: the file ends with fewer vertex statuses than"},
      {"five_entries.sel", "quarter_turn.def", false, "expected 6, found 5"},
      {"seven_entries.sel", "quarter_turn.def", false, "line 8: the file has more vertex statuses than the mesh"},
      {"seven_entries.sel", "quarter_turn.def", false, "expected 6, found 7"},
      {"status_three.sel", "quarter_turn.def", false, "line 5: vertex 3 has status 3; expected 0 (fixed), 1 (free)"},
      {"word_status.sel", "quarter_turn.def", false, "line 5: \"handle\" (vertex 3) is not an integer"},
      {"fractional_status.sel", "quarter_turn.def", false, "line 5: \"1.5\" (vertex 3) is not an integer"},
      {"no_handle.sel", "quarter_turn.def", false, "no vertex has status 2"},
      {"no_such_file.sel", "quarter_turn.def", false, "cannot open the .sel file"},
      {"six.sel", "no_such_file.def", true, "cannot open the .def file"},
      {"six.sel", "fifteen_numbers.def", true, "line 5: the file ends after 15 numbers, but a 4 by 4 matrix needs 16"},
      {"six.sel", "seventeen_numbers.def", true, "line 6: a 17th value \"7\""},
      {"six.sel", "nan_entry.def", true, "line 3: \"nan\" is not a finite number (matrix entry 2,2)"},
      {"six.sel", "word_entry.def", true, "line 4: \"x\" is not a finite number (matrix entry 3,4)"},
      {"six.sel", "projective_row.def", true, "line 5: the matrix's last row is 0 0 1 1, but an affine motion needs"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.sel + " + " + c.def);
    const std::string message =
        inputErrorOf([&] { arap::readSurveyConstraints(selectionFixture(c.sel), selectionFixture(c.def), 6); });
    EXPECT_NE(message.find(c.aboutDef ? c.def : c.sel), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
}

TEST(ReadSurveyConstraints, LoadsTheFourBenchmarkSetsWithTheirPublishedCounts) {
  struct Case {
    std::string name;
    int vertices, fixed, handle;
  };
  // Counts from ../shared/data/meshes/SOURCES.md.
  for (const auto& c : {Case{"bar", 6084, 382, 580}, Case{"cactus", 5261, 446, 418}, Case{"cylinder", 4802, 241, 241},
                        Case{"plane", 40401, 1809, 1608}}) {
    SCOPED_TRACE(c.name);
    ARAP_REQUIRE_SHARED_MESH(sel, "survey_" + c.name + ".sel");
    ARAP_REQUIRE_SHARED_MESH(def, "survey_" + c.name + ".def");
    const auto constraints = arap::readSurveyConstraints(sel, def, c.vertices);
    EXPECT_EQ(static_cast<int>(constraints.stable.size()), c.fixed);
    ASSERT_EQ(constraints.handles.size(), 1u);
    EXPECT_EQ(static_cast<int>(constraints.handles[0].vertices.size()), c.handle);
    EXPECT_NO_THROW(constraints.validate(c.vertices, sel));
    // The mesh of another benchmark set has another vertex count, and is refused.
    EXPECT_THROW(arap::readSurveyConstraints(sel, def, c.vertices + 1), InputError);
  }
}

TEST(ReadSurveyConstraints, DefMotionMapsEachHandleVertexOntoTheLaplacianEditingResult) {
  for (const std::string name : {"bar", "cactus", "cylinder", "plane"}) {
    SCOPED_TRACE(name);
    ARAP_REQUIRE_SHARED_MESH(restPath, "survey_" + name + ".off");
    ARAP_REQUIRE_SHARED_MESH(editedPath, "survey_" + name + "_laplacian.off");
    ARAP_REQUIRE_SHARED_MESH(sel, "survey_" + name + ".sel");
    ARAP_REQUIRE_SHARED_MESH(def, "survey_" + name + ".def");
    const arap::Positions rest = readPositions(restPath);
    const arap::Positions edited = readPositions(editedPath);
    ASSERT_EQ(rest.rows(), edited.rows());
    const auto constraints = arap::readSurveyConstraints(sel, def, static_cast<int>(rest.rows()));
    const auto& group = constraints.handles.at(0);
    double largestError = 0;
    bool anyMoved = false;
    for (const int v : group.vertices) {
      const Eigen::Vector3d p = rest.row(v).transpose();
      const Eigen::Vector3d center = *group.motion.center;
      const Eigen::Vector3d target = group.motion.linear * (p - center) + center + group.motion.translation;
      largestError = std::max(largestError, (target - edited.row(v).transpose()).norm());
      anyMoved = anyMoved || (target - p).norm() > 100 * kSurveyPrintedPrecision;
    }
    EXPECT_LT(largestError, kSurveyPrintedPrecision);
    EXPECT_TRUE(anyMoved) << "the motion should move the handle, or this test proves nothing";
  }
}

TEST(ReadDmatSelection, ReadsTheKnightSelectionOfLibiglsTutorial405) {
  ARAP_REQUIRE_SHARED_MESH(path, "decimated-knight-selection.dmat");
  const auto selection = arap::readDmatSelection(path);
  EXPECT_EQ(selection.size(), 502u);
  EXPECT_EQ(countValues(selection), (std::map<int, int>{{-1, 429}, {0, 21}, {1, 27}, {2, 25}}));
}

TEST(ReadDmatSelection, ReadsTheMaxSelectionOfLibiglsTutorial401) {
  ARAP_REQUIRE_SHARED_MESH(path, "decimated-max-selection.dmat");
  const auto selection = arap::readDmatSelection(path);
  EXPECT_EQ(selection.size(), 5272u);
  EXPECT_EQ(countValues(selection), (std::map<int, int>{{-1, 2901}, {0, 2214}, {1, 90}, {2, 67}}));
}

TEST(ReadDmatSelection, ReadsColumnAndRowVectorsAlike) {
  const std::vector<int> expected{-1, 0, 0, 1, 1, 2, -1, 2};
  EXPECT_EQ(arap::readDmatSelection(selectionFixture("eight_vertices.dmat")), expected);
  EXPECT_EQ(arap::readDmatSelection(selectionFixture("row_vector.dmat")), expected);
}

TEST(ReadDmatSelection, AcceptsCrlfBlankLinesAndIntegersWrittenAsDecimals) {
  EXPECT_EQ(arap::readDmatSelection(selectionFixture("crlf_decimal.dmat")), (std::vector<int>{-1, 2, 0, 1}));
}

TEST(ReadDmatSelection, RefusesEachBrokenFileNamingTheFileAndTheLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"below_minus_one.dmat", "line 4: entry 2 is -2; expected -1 (free) or a group number k >= 0"},
      {"non_integer.dmat", "line 4: entry 2 is \"1.5\", which is not an integer"},
      {"word_value.dmat", "line 3: entry 1 is \"zero\", which is not an integer"},
      {"too_few_values.dmat", "line 5: the header declares 5 values, but the file holds 4"},
      {"too_many_values.dmat", "line 5: the header declares 3 values, but the file holds 4"},
      {"two_columns.dmat", "line 1: the header declares 2 columns and 3 rows, but a selection is a vector"},
      {"bad_header.dmat", "line 1: the header \"selection of\" is not two non-negative integers"},
      {"binary.dmat", "line 1: this is a binary .dmat file (header \"0 0\"), which is not supported"},
      {"no_such_file.dmat", "cannot open the .dmat file"},
  };
  for (const auto& [name, expected] : cases) {
    SCOPED_TRACE(name);
    const std::string message = inputErrorOf([&] { arap::readDmatSelection(selectionFixture(name)); });
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
}

}  // namespace

namespace {

TEST(ReadDmatSelection, RefusesADeviceThatWouldNeverEnd) {
  const std::string message = inputErrorOf([] { arap::readDmatSelection("/dev/zero"); });
  EXPECT_NE(message.find("/dev/zero: this is not a regular file"), std::string::npos) << message;
}

}  // namespace
