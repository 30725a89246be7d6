#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <tuple>

#include "arap/errors.h"
#include "text_file.h"
#include "volume_layout.h"

namespace arap {
namespace {

/// A tetrahedron counts as flat when six times its volume is below this fraction of its longest edge cubed: rounding
/// in the triple product of truly coplanar corners stays near 1e-16 of it, while a regular tetrahedron has 0.7 and a
/// sliver that a mesher keeps rarely less than 1e-6.
constexpr double kZeroVolumeRelative = 1e-12;

class Places {
 public:
  explicit Places(const VolumeSoup& soup) : soup_(soup) {}

  /// "name: line L: " for a problem at tetrahedron t.
  std::string at(std::size_t t) const {
    return soup_.tetrahedronFileName + ": line " + std::to_string(soup_.tetrahedronLines[t]) + ": ";
  }
  std::string tetrahedron(std::size_t t) const {
    return soup_.tetrahedronNoun + " " + std::to_string(soup_.tetrahedronNumbers[t]);
  }
  /// "element 4 (line 20)".
  std::string tetrahedronAndLine(std::size_t t) const {
    return tetrahedron(t) + " (line " + std::to_string(soup_.tetrahedronLines[t]) + ")";
  }
  std::string vertex(int v) const { return std::to_string(soup_.pointNumbers[static_cast<std::size_t>(v)]); }
  std::string vertices(const int* v, int count) const {
    std::string joined;
    for (int k = 0; k < count; ++k) joined += (k == 0 ? "" : k + 1 == count ? " and " : ", ") + vertex(v[k]);
    return joined;
  }

 private:
  const VolumeSoup& soup_;
};

/// Six times the signed volume of tetrahedron `tet`, and its longest edge cubed.
std::pair<double, double> signedVolume(const VolumeSoup& soup, const std::array<int, 4>& tet) {
  const Eigen::Vector3d& p0 = soup.points[static_cast<std::size_t>(tet[0])];
  const Eigen::Vector3d e1 = soup.points[static_cast<std::size_t>(tet[1])] - p0;
  const Eigen::Vector3d e2 = soup.points[static_cast<std::size_t>(tet[2])] - p0;
  const Eigen::Vector3d e3 = soup.points[static_cast<std::size_t>(tet[3])] - p0;
  const double longest =
      std::max({e1.norm(), e2.norm(), e3.norm(), (e2 - e1).norm(), (e3 - e1).norm(), (e3 - e2).norm()});
  return {e1.cross(e2).dot(e3), longest * longest * longest};
}

void checkCorners(const VolumeSoup& soup, const Places& places) {
  for (std::size_t t = 0; t < soup.tetrahedra.size(); ++t) {
    auto sorted = soup.tetrahedra[t];
    std::sort(sorted.begin(), sorted.end());
    for (int k = 0; k + 1 < 4; ++k) {
      if (sorted[k] == sorted[k + 1]) {
        throw InputError(places.at(t) + places.tetrahedron(t) + " uses vertex " + places.vertex(sorted[k]) +
                         " more than once; a tetrahedron needs four distinct corners.");
      }
    }
  }
}

/// Refuses flat tetrahedra and mixed orientations; returns whether the file's tetrahedra are negatively oriented.
bool checkVolumes(const VolumeSoup& soup, const Places& places) {
  bool negative = false;
  for (std::size_t t = 0; t < soup.tetrahedra.size(); ++t) {
    const auto [volume, scale] = signedVolume(soup, soup.tetrahedra[t]);
    if (!(std::abs(volume) > kZeroVolumeRelative * scale)) {
      throw InputError(places.at(t) + places.tetrahedron(t) + " (vertices " +
                       places.vertices(soup.tetrahedra[t].data(), 4) +
                       ") has zero volume: its corners lie in one plane; remove it or move its vertices.");
    }
    if (t == 0) {
      negative = volume < 0;
    } else if ((volume < 0) != negative) {
      throw InputError(places.at(t) + places.tetrahedron(t) + " is " + (negative ? "positively" : "negatively") +
                       " oriented, but the tetrahedra before it, from " + places.tetrahedronAndLine(0) + " on, are " +
                       (negative ? "negatively" : "positively") +
                       " oriented; a mesh's tetrahedra must all have the same orientation (swap two corners of the "
                       "odd ones).");
    }
  }
  return negative;
}

void checkDuplicates(const VolumeSoup& soup, const Places& places) {
  std::vector<std::pair<std::array<int, 4>, std::size_t>> sorted(soup.tetrahedra.size());
  for (std::size_t t = 0; t < soup.tetrahedra.size(); ++t) {
    sorted[t] = {soup.tetrahedra[t], t};
    std::sort(sorted[t].first.begin(), sorted[t].first.end());
  }
  std::sort(sorted.begin(), sorted.end());
  std::size_t worst = sorted.size();  // The later of the first pair in file order, so the message is deterministic.
  std::size_t first = 0;
  for (std::size_t k = 1; k < sorted.size(); ++k) {
    if (sorted[k].first == sorted[k - 1].first && sorted[k].second < worst) {
      worst = sorted[k].second;
      first = sorted[k - 1].second;
    }
  }
  if (worst == sorted.size()) return;
  throw InputError(places.at(worst) + places.tetrahedron(worst) + " has the same corners as " +
                   places.tetrahedronAndLine(first) + "; remove one of them.");
}

/// Whether the cyclic order of `face` is the even permutation of its sorted corners.
bool evenOrder(const std::array<int, 3>& face) {
  const int inversions = (face[0] > face[1]) + (face[0] > face[2]) + (face[1] > face[2]);
  return inversions % 2 == 0;
}

/// Each face may belong to two tetrahedra, which (all positively oriented now) must use it in opposite orders: from
/// the same side they would overlap.
void checkFaces(const VolumeSoup& soup, const Places& places, const Tetrahedra& tetrahedra) {
  struct Use {
    std::array<int, 3> key;
    std::size_t tetrahedron;
    bool even;
  };
  std::vector<Use> uses;
  uses.reserve(4 * soup.tetrahedra.size());
  for (std::size_t t = 0; t < soup.tetrahedra.size(); ++t) {
    for (const auto& corners : kTetrahedronFaces) {
      std::array<int, 3> face;
      for (int k = 0; k < 3; ++k) face[k] = tetrahedra(static_cast<Eigen::Index>(t), corners[k]);
      const bool even = evenOrder(face);
      std::sort(face.begin(), face.end());
      uses.push_back({face, t, even});
    }
  }
  std::sort(uses.begin(), uses.end(),
            [](const Use& a, const Use& b) { return std::tie(a.key, a.tetrahedron) < std::tie(b.key, b.tetrahedron); });
  // The problem whose last tetrahedron comes first in the file is reported, whatever the vertex numbering.
  std::size_t worst = soup.tetrahedra.size();
  std::string message;
  for (std::size_t at = 0; at < uses.size();) {
    std::size_t end = at + 1;
    while (end < uses.size() && uses[end].key == uses[at].key) ++end;
    const std::size_t last = uses[std::min(end - 1, at + 2)].tetrahedron;
    if (end - at > 2 && last < worst) {
      worst = last;
      message = places.at(last) + "the face with vertices " + places.vertices(uses[at].key.data(), 3) + " belongs to " +
                places.tetrahedronAndLine(uses[at].tetrahedron) + ", " +
                places.tetrahedronAndLine(uses[at + 1].tetrahedron) + " and " + places.tetrahedron(last) +
                "; a face may belong to at most two tetrahedra (the volume is not manifold there).";
    } else if (end - at == 2 && uses[at].even == uses[at + 1].even && last < worst) {
      worst = last;
      message = places.at(last) + places.tetrahedron(last) + " lies on the same side of its face with vertices " +
                places.vertices(uses[at].key.data(), 3) + " as " + places.tetrahedronAndLine(uses[at].tetrahedron) +
                ": the two overlap; a volume's tetrahedra must meet from opposite sides.";
    }
    at = end;
  }
  if (!message.empty()) throw InputError(message);
}

}  // namespace

LoadedVolume buildVolume(VolumeSoup soup) {
  if (soup.tetrahedra.empty()) {
    throw InputError(soup.tetrahedronFileName +
                     ": the file holds no tetrahedra; a volume mesh to deform needs at least one.");
  }
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    if (!soup.points[v].allFinite()) {
      throw InputError(soup.fileName + ": vertex " + std::to_string(soup.pointNumbers[v]) +
                       " has a coordinate that is not a finite number.");
    }
  }
  const Places places(soup);
  checkCorners(soup, places);
  const bool negative = checkVolumes(soup, places);
  checkDuplicates(soup, places);

  LoadedVolume loaded;
  VolumeDocument& document = loaded.mesh;
  document.format = soup.format;
  document.source = soup.source;
  document.positions.resize(static_cast<Eigen::Index>(soup.points.size()), 3);
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    document.positions.row(static_cast<Eigen::Index>(v)) = soup.points[v].transpose();
  }
  document.tetrahedra.resize(static_cast<Eigen::Index>(soup.tetrahedra.size()), 4);
  for (std::size_t t = 0; t < soup.tetrahedra.size(); ++t) {
    auto tet = soup.tetrahedra[t];
    if (negative) std::swap(tet[2], tet[3]);
    for (int k = 0; k < 4; ++k) document.tetrahedra(static_cast<Eigen::Index>(t), k) = tet[k];
  }
  checkFaces(soup, places, document.tetrahedra);

  const auto allZero = [](const std::vector<int>& labels) {
    return std::all_of(labels.begin(), labels.end(), [](int label) { return label == 0; });
  };
  if (!allZero(soup.vertexLabels)) document.vertexLabels = std::move(soup.vertexLabels);
  if (!allZero(soup.tetrahedronLabels)) document.tetrahedronLabels = std::move(soup.tetrahedronLabels);

  std::vector<bool> used(soup.points.size(), false);
  for (const auto& tet : soup.tetrahedra) {
    for (const int v : tet) used[static_cast<std::size_t>(v)] = true;
  }
  const auto unused = std::count(used.begin(), used.end(), false);
  loaded.warnings = std::move(soup.warnings);
  if (unused > 0) {
    loaded.warnings.push_back(soup.fileName + ": " + counted(unused, "vertex is", "vertices are") +
                              " used by no tetrahedron; they are kept and written back as they are.");
  }
  if (negative) {
    loaded.notices.push_back(soup.tetrahedronFileName +
                             ": the tetrahedra are all negatively oriented; they are read with their last two corners "
                             "swapped and written back as they were.");
  }
  soup.layout->format = soup.format;
  soup.layout->flipped = negative;
  soup.layout->tetrahedra = document.tetrahedra;
  document.layout = std::move(soup.layout);
  return loaded;
}

}  // namespace arap
