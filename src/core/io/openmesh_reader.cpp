#include "openmesh_reader.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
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
#include "file_layout.h"
#include "openmesh_precheck.h"
#include "text_file.h"

namespace arap {
namespace {

/// OpenMesh traits with double-precision points and normals (OpenMesh's default is float).
struct DoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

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

/// The parts of an STL that its facets do not hold (precheckStl has accepted `text`).
StlLayout stlLayoutOf(const std::string& text) {
  StlLayout layout;
  std::uint64_t declared = 0;
  if (text.size() >= 84) {
    for (int k = 3; k >= 0; --k) declared = declared << 8 | static_cast<unsigned char>(text[80 + k]);
  }
  layout.binary = text.size() >= 84 && 84 + 50 * declared == text.size();
  if (layout.binary) {
    layout.header = text.substr(0, 80);
    layout.attributes.resize(declared);
    for (std::uint64_t f = 0; f < declared; ++f) {
      const std::size_t at = 84 + 50 * f + 48;
      layout.attributes[f] = static_cast<std::uint16_t>(static_cast<unsigned char>(text[at]) |
                                                        static_cast<unsigned char>(text[at + 1]) << 8);
    }
    return layout;
  }
  const std::string first = text.substr(0, text.find('\n'));
  const std::size_t name = first.find_first_not_of(" \t\r", first.find_first_not_of(" \t") + 5);
  if (name != std::string::npos) layout.header = first.substr(name, first.find_last_not_of(" \t\r") - name + 1);
  return layout;
}

/// The facets the STL `text` holds: its declared count when binary, its `facet` statements when ASCII.
std::size_t stlFacetCount(const std::string& text, const StlLayout& layout) {
  if (layout.binary) return layout.attributes.size();
  std::size_t count = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t word = text.find_first_not_of(" \t\r", at);
    if (word != std::string::npos && text.compare(word, 5, "facet") == 0) ++count;
    const std::size_t end = text.find('\n', at);
    at = end == std::string::npos ? text.size() : end + 1;
  }
  return count;
}

}  // namespace

PolygonSoup readWithOpenMesh(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto layout = std::make_shared<FileLayout>();
  std::size_t facets = 0;
  {
    const std::string text = readWholeFile(path);
    precheckStl(path, text);
    layout->details = stlLayoutOf(text);
    facets = stlFacetCount(text, std::get<StlLayout>(layout->details));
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
  soup.document.format = MeshFormat::Stl;
  soup.document.source = path;
  // The attribute words follow the facets only when OpenMesh kept every facet, in order.
  auto& stl = std::get<StlLayout>(layout->details);
  if (stl.attributes.size() != mesh.n_faces()) stl.attributes.clear();
  soup.document.layout = std::move(layout);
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
    soup.points.emplace_back(p[0], p[1], p[2]);
  }
  for (const auto vh : mesh.vertices()) {
    if (renumbered[vh.idx()] >= 0) continue;
    const auto& p = mesh.point(vh);
    const auto found = originals.find({p[0], p[1], p[2]});
    if (found != originals.end()) {
      renumbered[vh.idx()] = found->second;
    } else {
      renumbered[vh.idx()] = static_cast<int>(soup.points.size());
      soup.points.emplace_back(p[0], p[1], p[2]);
    }
  }
  int failedFaces = 0;
  std::vector<int> triangle(3);
  for (const auto fh : mesh.faces()) {
    int corner = 0;
    for (const auto vh : mesh.fv_range(fh)) triangle[corner++] = renumbered[vh.idx()];
    appendPolygon(soup, triangle);
    failedFaces += mesh.status(fh).fixed_nonmanifold() ? 1 : 0;
  }
  if (mesh.n_faces() < facets) {
    soup.readerWarnings.push_back(name + ": " + std::to_string(facets - mesh.n_faces()) + " of the " +
                                  std::to_string(facets) + " facets were dropped: two of their corners are the same "
                                  "point, so they have no area and no orientation; the output leaves them out.");
  }
  // A binary STL can hold NaN or infinite coordinates, on which OpenMesh drops the facet: refused before the
  // points of dropped facets go.
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    const Eigen::Vector3d& p = soup.points[v];
    if (p.allFinite()) continue;
    throw InputError(name + ": vertex " + std::to_string(v) + " has a coordinate that is not a finite number (" +
                     std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + ").");
  }
  // An STL has no vertex list: its vertices are numbered in the order the facets first use them (as OpenMesh does
  // while every facet is kept), and a point only a dropped facet had is no vertex of the mesh.
  std::vector<int> firstUse(soup.points.size(), -1);
  std::vector<Eigen::Vector3d> points;
  points.reserve(soup.points.size());
  for (int& v : soup.cornerVertices) {
    if (firstUse[v] < 0) {
      firstUse[v] = static_cast<int>(points.size());
      points.push_back(soup.points[v]);
    }
    v = firstUse[v];
  }
  soup.points = std::move(points);
  if (duplicatedCount > 0) {
    buildMesh(soup);  // throws the precise message in all but contrived cases
    throw InputError(name + ": OpenMesh could add " + std::to_string(failedFaces) +
                     " faces only by duplicating their vertices: the mesh has non-manifold edges or vertices, "
                     "duplicate faces or inconsistently oriented neighbouring faces; repair it first.");
  }
  return soup;
}

}  // namespace arap
