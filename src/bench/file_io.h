#pragma once
/// `arap_bench io`: reading and writing a case's mesh in OFF, OBJ and binary PLY, ours (readMesh, writeMesh back to
/// the same format) against OpenMesh's own reader and writer on the same files.

#include <filesystem>
#include <string>

namespace arap::bench {

/// What `arap_bench io` measures and where.
struct FileIoSettings {
  std::string spec;                 ///< The case (bench_case.h); its mesh is what is read and written.
  std::filesystem::path directory;  ///< Where the files go (created; they are large, and removed afterwards).
  int repeats = 3;                  ///< Reads and writes per tool and format; medians are reported.
  std::string jsonPath;             ///< Where to write every number (empty: nowhere).
};

/// Writes the case's mesh with OpenMesh as OFF, OBJ and binary little-endian PLY (so that both readers read the
/// same files), then times, `repeats` times each: our readMesh, our writeMesh of what it read back to the same
/// format, OpenMesh's read_mesh (double points) and its write_mesh. Prints one line per format with the medians.
void runFileIo(const FileIoSettings& settings);

}  // namespace arap::bench
