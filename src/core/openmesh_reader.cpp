#include "openmesh_reader.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <array>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>

#include "arap/errors.h"
#include "openmesh_precheck.h"
#include "text_file.h"

namespace arap {
namespace {

/// Sends what OpenMesh writes on omerr() into `sink` instead of the console for as long as it lives. omerr() is
/// connected to std::cerr, so std::cerr's buffer is swapped: OpenMesh 9.0's mostream::disconnect() forgets its
/// target without deleting it (16 bytes leaked per call, which LeakSanitizer reports), so connecting a sink and
/// disconnecting std::cerr for every read is not an option. Anything else written to std::cerr meanwhile lands in
/// `sink` too, which the caller treats as a warning at most.
class OpenMeshErrorCapture {
 public:
  explicit OpenMeshErrorCapture(std::ostringstream& sink) : previous_(std::cerr.rdbuf(sink.rdbuf())) {}
  ~OpenMeshErrorCapture() {
    omerr().flush();
    std::cerr.rdbuf(previous_);
  }
  OpenMeshErrorCapture(const OpenMeshErrorCapture&) = delete;
  OpenMeshErrorCapture& operator=(const OpenMeshErrorCapture&) = delete;

 private:
  std::streambuf* previous_;
};

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

std::string firstLine(const std::string& text) {
  const auto end = text.find('\n');
  return text.substr(0, end);
}

/// The face count of a PLY header ("element face N"), or -1 when the header cannot be read; OpenMesh splits polygons
/// into a TriMesh without saying so, and comparing counts is the only way to tell.
std::int64_t declaredPlyFaceCount(const std::filesystem::path& path) {
  constexpr std::size_t kMaxHeaderBytes = 1 << 16;
  std::ifstream stream(path, std::ios::binary);
  std::string line;
  for (std::size_t read = 0; read < kMaxHeaderBytes && std::getline(stream, line); read += line.size() + 1) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == "end_header") break;
    std::istringstream words(line);
    std::string element, name;
    std::int64_t count = -1;
    if (words >> element >> name >> count && element == "element" && name == "face") return count;
  }
  return -1;
}

}  // namespace

PolygonSoup readWithOpenMesh(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  {
    const std::string text = readWholeFile(path);
    if (extension == ".ply") precheckPly(path, text);
    if (extension == ".stl") precheckStl(path, text);
  }
  TriMesh mesh;
  // With status attributes, OpenMesh's importer marks the faces it could only add by duplicating their vertices.
  mesh.request_vertex_status();
  mesh.request_face_status();
  std::ostringstream errors;
  bool read = false;
  {
    // omerr() and std::cerr are global: two reads at once would mix their reports and restore the wrong buffer.
    static std::mutex omerrMutex;
    const std::lock_guard<std::mutex> lock(omerrMutex);
    OpenMeshErrorCapture capture(errors);
    OpenMesh::IO::Options options;
    read = OpenMesh::IO::read_mesh(mesh, name, options);
  }
  const std::string reported = errors.str();
  if (!read) {
    throw InputError(name + ": OpenMesh could not read the file" +
                     (reported.empty() ? std::string() : " (it reported: " + firstLine(reported) + ")") +
                     "; check that it is a valid " + path.extension().string() + " file.");
  }
  if (occurrences(reported, "invalid vertex index") > 0 || occurrences(reported, "invalid faces") > 0) {
    throw InputError(name + ": a face refers to a vertex that does not exist, so OpenMesh dropped it (it reported: " +
                     firstLine(reported) + ").");
  }
  if (occurrences(reported, "equal vertices") > 0) {
    throw InputError(name + ": a face uses the same vertex more than once (OpenMesh: " + firstLine(reported) + ").");
  }

  PolygonSoup soup;
  soup.fileName = name;
  if (!reported.empty()) {
    soup.readerWarnings.push_back(name + ": OpenMesh reported while reading: " + firstLine(reported) + ".");
  }
  // A duplicated vertex is a copy of an original one at the same point: map it back, so that the soup has the file's
  // connectivity and the common checks name the broken edge or vertex. Copies may be interleaved (STL adds vertices
  // face by face), so the originals are renumbered in order.
  std::map<std::array<double, 3>, int> originals;
  std::vector<int> renumbered(mesh.n_vertices(), -1);
  int duplicatedCount = 0;
  for (const auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    if (mesh.status(vh).fixed_nonmanifold()) {
      ++duplicatedCount;
      continue;
    }
    renumbered[vh.idx()] = static_cast<int>(soup.points.size());
    originals.emplace(std::array<double, 3>{p[0], p[1], p[2]}, renumbered[vh.idx()]);
    soup.points.push_back(p);
  }
  for (const auto vh : mesh.vertices()) {
    if (renumbered[vh.idx()] >= 0) continue;
    const auto& p = mesh.point(vh);
    const auto found = originals.find({p[0], p[1], p[2]});
    if (found != originals.end()) {
      renumbered[vh.idx()] = found->second;
    } else {
      renumbered[vh.idx()] = static_cast<int>(soup.points.size());
      soup.points.push_back(p);
    }
  }
  int failedFaces = 0;
  soup.triangles.reserve(mesh.n_faces());
  for (const auto fh : mesh.faces()) {
    std::array<int, 3> triangle{};
    int corner = 0;
    for (const auto vh : mesh.fv_range(fh)) triangle[corner++] = renumbered[vh.idx()];
    soup.triangles.push_back(triangle);
    soup.triangleFaces.push_back(fh.idx());
    failedFaces += mesh.status(fh).fixed_nonmanifold() ? 1 : 0;
  }
  if (extension == ".ply") {
    const std::int64_t declared = declaredPlyFaceCount(path);
    const auto triangles = static_cast<std::int64_t>(mesh.n_faces());
    if (declared >= 0 && triangles > declared) {
      soup.readerNotices.push_back(name + ": polygons with more than 3 vertices were split into triangles (" +
                                   std::to_string(declared) + " faces became " + std::to_string(triangles) +
                                   " triangles).");
    }
  }
  if (duplicatedCount > 0) {
    buildMesh(soup);  // throws the precise message in all but contrived cases
    throw InputError(name + ": OpenMesh could add " + std::to_string(failedFaces) +
                     " faces only by duplicating their vertices: the mesh has non-manifold edges or vertices, "
                     "duplicate faces or inconsistently oriented neighbouring faces; repair it first.");
  }
  return soup;
}

}  // namespace arap
