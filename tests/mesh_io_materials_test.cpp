// A written mesh opens whole in other programs: an OBJ output carries its own material library, beside it and named
// after it, whose texture paths resolve from the output's folder (copies beside the output, never over another
// file); a PLY output names its texture with MeshLab's `comment TextureFile`. The input's library is never rewritten.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "cli_support.h"
#include "mesh_io_expectations.h"

namespace arap {
namespace {

namespace fs = std::filesystem;
using test::meshFixture;
using test::readText;
using test::TemporaryFolder;

void writeText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> wordsOf(const std::string& line) {
  std::istringstream stream(line.substr(0, line.find('#')));
  std::vector<std::string> words;
  for (std::string word; stream >> word;) words.push_back(word);
  return words;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

// A library with a texture of every kind, options included, one of them in a folder below the library's.
const char* const kLibrary =
    "# Every kind of texture statement.\n"
    "newmtl red\n"
    "Kd 1 0 0\n"
    "map_Kd -s 1 1 1 checker.png\n"
    "map_Ks -o 0.5 0.5 -clamp on textures/shine.png\n"
    "bump -bm 0.25 textures/bumps.png\n"
    "refl -type sphere checker.png\n"
    "newmtl blue\n"
    "Kd 0 0 1\n";

/// The textured cube of quads in `folder`/in, with kLibrary as its library and the images it names.
fs::path texturedInput(const fs::path& folder) {
  const fs::path in = folder / "in";
  fs::create_directories(in / "textures");
  fs::copy_file(meshFixture("round_trip/textured_quads.obj"), in / "cube.obj");
  fs::copy_file(meshFixture("round_trip/checker.png"), in / "checker.png");
  writeText(in / "textured_quads.mtl", kLibrary);
  writeText(in / "textures" / "shine.png", "not a real image: only its bytes are compared");
  writeText(in / "textures" / "bumps.png", "another image's bytes");
  return in / "cube.obj";
}

/// Expects the library at `written` to be the input library `original` statement for statement, each texture
/// statement with its options as they were and a file name that resolves from `written`'s folder, without `..`, to
/// the same bytes as the original's texture.
void expectCarried(const fs::path& original, const fs::path& written) {
  const auto before = linesOf(readText(original)), after = linesOf(readText(written));
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t k = 0; k < before.size(); ++k) {
    const auto was = wordsOf(before[k]), is = wordsOf(after[k]);
    const bool texture = !was.empty() && (was[0].rfind("map_", 0) == 0 || was[0] == "bump" || was[0] == "refl");
    if (!texture) {
      EXPECT_EQ(after[k], before[k]);
      continue;
    }
    ASSERT_EQ(is.size(), was.size()) << after[k];
    EXPECT_EQ(std::vector<std::string>(is.begin(), is.end() - 1), std::vector<std::string>(was.begin(), was.end() - 1))
        << "the keyword and options are kept: " << after[k];
    EXPECT_EQ(is.back().find(".."), std::string::npos) << after[k];
    EXPECT_FALSE(fs::path(is.back()).is_absolute()) << after[k];
    const fs::path image = written.parent_path() / is.back();
    ASSERT_TRUE(fs::is_regular_file(image)) << after[k] << " names no file beside the output";
    EXPECT_EQ(readText(image), readText(original.parent_path() / was.back())) << after[k];
  }
}

TEST(MaterialOutput, AnObjElsewhereGetsItsOwnLibraryNamedAfterItWithTheTexturesCopiedBesideIt) {
  TemporaryFolder folder;
  const fs::path input = texturedInput(folder.path());
  const std::string libraryBefore = readText(input.parent_path() / "textured_quads.mtl");
  const fs::path output = folder.path() / "out" / "deep" / "result.obj";
  fs::create_directories(output.parent_path());
  EXPECT_TRUE(writeMesh(output, readMesh(input).mesh).empty());

  const auto lines = linesOf(readText(output));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "mtllib result.mtl");
  expectCarried(input.parent_path() / "textured_quads.mtl", output.parent_path() / "result.mtl");
  EXPECT_TRUE(fs::is_regular_file(output.parent_path() / "checker.png"));
  EXPECT_TRUE(fs::is_regular_file(output.parent_path() / "shine.png")) << "copied flat, beside the output";
  EXPECT_EQ(readText(input.parent_path() / "textured_quads.mtl"), libraryBefore) << "the input's library is untouched";

  const LoadedMesh reread = readMesh(output);
  EXPECT_TRUE(reread.warnings.empty()) << reread.warnings.front();
  ASSERT_EQ(reread.mesh.materials.size(), 2u);
  EXPECT_TRUE(fs::equivalent(reread.mesh.materials[0].diffuseTexture, output.parent_path() / "checker.png"));
}

TEST(MaterialOutput, AnotherFileOfATexturesNameIsNeverOverwrittenAndTheSameImageIsReused) {
  TemporaryFolder folder;
  const fs::path input = texturedInput(folder.path());
  const fs::path output = folder.path() / "out" / "result.obj";
  writeText(output.parent_path() / "checker.png", "the user's own checker.png");
  const MeshDocument document = readMesh(input).mesh;
  writeMesh(output, document);

  EXPECT_EQ(readText(output.parent_path() / "checker.png"), "the user's own checker.png");
  expectCarried(input.parent_path() / "textured_quads.mtl", output.parent_path() / "result.mtl");
  const std::string library = readText(output.parent_path() / "result.mtl");
  EXPECT_NE(library.find("map_Kd -s 1 1 1 checker-2.png\n"), std::string::npos) << library;

  // Written again: the copy made the first time has the same bytes and is named again; no third file appears.
  writeMesh(output, document);
  EXPECT_EQ(readText(output.parent_path() / "result.mtl"), library);
  EXPECT_FALSE(fs::exists(output.parent_path() / "checker-3.png"));
}

TEST(MaterialOutput, AnObjInTheInputsFolderNamesTheTexturesThereWithoutCopies) {
  TemporaryFolder folder;
  const fs::path input = texturedInput(folder.path());
  const fs::path library = input.parent_path() / "textured_quads.mtl";
  const std::string libraryBefore = readText(library);
  const fs::path output = input.parent_path() / "result.obj";
  EXPECT_TRUE(writeMesh(output, readMesh(input).mesh).empty());

  EXPECT_EQ(linesOf(readText(output))[0], "mtllib result.mtl");
  EXPECT_EQ(readText(input.parent_path() / "result.mtl"), libraryBefore)
      << "every texture already resolves from the output's folder, by the same names";
  EXPECT_FALSE(fs::exists(input.parent_path() / "checker-2.png"));
  EXPECT_FALSE(fs::exists(input.parent_path() / "shine.png")) << "a texture below the output's folder is not copied";
  EXPECT_EQ(readText(library), libraryBefore);
}

TEST(MaterialOutput, TheInputsOwnLibraryIsNeverRewritten) {
  // Written over itself (the CLI and the viewer allow it with --force): the .mtl named after the output is the
  // input's library, which is named as it is and left alone.
  TemporaryFolder folder;
  const fs::path input = texturedInput(folder.path());
  const fs::path library = input.parent_path() / "textured_quads.mtl";
  const fs::path output = input.parent_path() / "textured_quads.obj";
  fs::rename(input, output);
  const auto written = fs::last_write_time(library) - std::chrono::hours(1);
  fs::last_write_time(library, written);
  EXPECT_TRUE(writeMesh(output, readMesh(output).mesh).empty());
  EXPECT_EQ(fs::last_write_time(library), written) << "the input's library was written";
  EXPECT_EQ(readText(library), kLibrary);
  EXPECT_EQ(linesOf(readText(output))[0], "mtllib textured_quads.mtl");
}

TEST(MaterialOutput, AMissingTextureIsAWarningNamingItAndTheRestIsWritten) {
  TemporaryFolder folder;
  const fs::path input = texturedInput(folder.path());
  writeText(input.parent_path() / "textured_quads.mtl", "newmtl red\nKd 1 0 0\nmap_Kd -s 1 1 1 gone.png\n");
  const fs::path output = folder.path() / "out" / "result.obj";
  fs::create_directories(output.parent_path());
  const auto warnings = writeMesh(output, readMesh(input).mesh);
  ASSERT_EQ(warnings.size(), 1u);
  test::expectMentions(warnings[0], {"textured_quads.mtl: line 3", "gone.png", "does not exist"});
  test::expectSentence(warnings[0]);
  EXPECT_EQ(readText(output.parent_path() / "result.mtl"), "newmtl red\nKd 1 0 0\nmap_Kd -s 1 1 1 gone.png\n");
  EXPECT_TRUE(fs::is_regular_file(output));
}

TEST(MaterialOutput, AFailureNamesTheFileAndLeavesNoneOfTheOthersBehind) {
  TemporaryFolder folder;
  const fs::path input = texturedInput(folder.path());
  const fs::path output = folder.path() / "out" / "result.obj";
  fs::create_directories(output.parent_path() / "result.mtl");  // A folder where the library goes.
  try {
    writeMesh(output, readMesh(input).mesh);
    ADD_FAILURE() << "the library could not be written, but writeMesh did not say so";
  } catch (const OutputError& error) {
    test::expectMentions(error.what(), {"result.mtl", "directory"});
  }
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(output.parent_path())) {
    left.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(left, std::vector<std::string>{"result.mtl"}) << "the texture copies made before are removed";
}

TEST(MaterialOutput, AMeshBuiltInMemoryWithMaterialsGetsALibraryOfThem) {
  TemporaryFolder folder;
  const fs::path texture = folder.path() / "images" / "wood.png";
  writeText(texture, "wood");
  MeshDocument document = readMesh(meshFixture("cube.off")).mesh;
  document.layout.reset();
  document.materials.push_back(Material{"wood", {0.5f, 0.25f, 1.0f}, texture});
  document.faceMaterials.assign(static_cast<std::size_t>(document.faceCount()), 0);
  const fs::path output = folder.path() / "out" / "box.obj";
  fs::create_directories(output.parent_path());
  writeMesh(output, document);
  EXPECT_EQ(readText(output.parent_path() / "box.mtl"),
            "# Written by arap\nnewmtl wood\nKd 0.5 0.25 1\nmap_Kd wood.png\n");
  EXPECT_EQ(readText(output.parent_path() / "wood.png"), "wood");
  const MeshDocument reread = readMesh(output).mesh;
  ASSERT_EQ(reread.materials.size(), 1u);
  EXPECT_EQ(reread.faceMaterials, document.faceMaterials);
}

TEST(MaterialOutput, APlyFromATexturedObjNamesItsTextureBesideItAndKeepsTheCornerTextureCoordinates) {
  TemporaryFolder folder;
  const MeshDocument cube = readMesh(meshFixture("round_trip/textured_quads.obj")).mesh;
  const fs::path output = folder.path() / "cube.ply";
  const auto warnings = writeMesh(output, cube);
  for (const auto& warning : warnings) {
    EXPECT_EQ(warning.find("texture coordinate"), std::string::npos) << "PLY keeps them: " << warning;
  }
  const std::string text = readText(output);
  const std::string header = text.substr(0, text.find("end_header"));
  EXPECT_NE(header.find("\ncomment TextureFile checker.png\n"), std::string::npos) << header;
  EXPECT_NE(header.find("\nproperty list uchar float texcoord\n"), std::string::npos) << header;
  EXPECT_EQ(readText(folder.path() / "checker.png"), readText(meshFixture("round_trip/checker.png")));

  const MeshDocument ply = readMesh(output).mesh;
  EXPECT_EQ(ply.faceStarts, cube.faceStarts);
  ASSERT_EQ(ply.cornerTexCoords.size(), cube.cornerTexCoords.size());
  for (std::size_t c = 0; c < cube.cornerTexCoords.size(); ++c) {
    const int t = cube.cornerTexCoords[c];
    const Eigen::RowVector2d expected = t >= 0 ? Eigen::RowVector2d(cube.texCoords.row(t)) : Eigen::RowVector2d(0, 0);
    EXPECT_EQ(ply.texCoords.row(ply.cornerTexCoords[c]), expected) << "corner " << c;  // 0 and 1: exact as floats.
  }
}

TEST(MaterialOutput, ATexturedPlyComesBackByteForByteWithItsTextureBesideIt) {
  TemporaryFolder folder;
  const fs::path first = folder.path() / "a" / "cube.ply";
  fs::create_directories(first.parent_path());
  writeMesh(first, readMesh(meshFixture("round_trip/textured_quads.obj")).mesh);
  const MeshDocument ply = readMesh(first).mesh;
  ASSERT_EQ(ply.materials.size(), 1u) << "the TextureFile is read as a material";
  EXPECT_TRUE(fs::equivalent(ply.materials[0].diffuseTexture, first.parent_path() / "checker.png"));
  EXPECT_EQ(ply.faceMaterials, std::vector<int>(6, 0));

  const fs::path second = folder.path() / "b" / "cube.ply";
  fs::create_directories(second.parent_path());
  EXPECT_TRUE(writeMesh(second, ply).empty());
  EXPECT_EQ(readText(second), readText(first));
  EXPECT_EQ(readText(second.parent_path() / "checker.png"), readText(meshFixture("round_trip/checker.png")));

  // Another checker.png where it goes: the copy takes another name, and only that header line changes.
  const fs::path third = folder.path() / "c" / "cube.ply";
  writeText(third.parent_path() / "checker.png", "the user's own checker.png");
  writeMesh(third, ply);
  std::string expected = readText(first);
  const std::string line = "comment TextureFile checker.png\n";
  expected.replace(expected.find(line), line.size(), "comment TextureFile checker-2.png\n");
  EXPECT_EQ(readText(third), expected);
  EXPECT_EQ(readText(third.parent_path() / "checker.png"), "the user's own checker.png");

  // As an OBJ: a library of the PLY's texture.
  const fs::path obj = folder.path() / "d" / "cube.obj";
  fs::create_directories(obj.parent_path());
  writeMesh(obj, ply);
  EXPECT_EQ(readText(obj.parent_path() / "cube.mtl"),
            "# Written by arap\nnewmtl material_0\nKd 1 1 1\nmap_Kd checker.png\n");
  const MeshDocument reread = readMesh(obj).mesh;
  EXPECT_EQ(reread.faceMaterials, ply.faceMaterials);
  EXPECT_EQ(reread.cornerTexCoords.size(), ply.cornerTexCoords.size());
}

}  // namespace
}  // namespace arap
