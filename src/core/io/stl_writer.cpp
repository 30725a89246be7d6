#include <Eigen/Geometry>
#include <cstring>

#include "file_layout.h"
#include "mesh_writers.h"

namespace arap {
namespace {

Eigen::Vector3d triangleNormal(const MeshDocument& document, Eigen::Index t) {
  const Eigen::Vector3d a = document.positions.row(document.triangles(t, 0)).transpose();
  const Eigen::Vector3d b = document.positions.row(document.triangles(t, 1)).transpose();
  const Eigen::Vector3d c = document.positions.row(document.triangles(t, 2)).transpose();
  const Eigen::Vector3d normal = (b - a).cross(c - a);
  const double length = normal.norm();
  return length > 0 ? Eigen::Vector3d(normal / length) : normal;
}

// STL is little-endian; so is every machine this builds for (x86-64 and arm64 Linux).
void appendFloat(std::string& out, double value) {
  const auto single = static_cast<float>(value);
  char bytes[4];
  std::memcpy(bytes, &single, 4);
  out.append(bytes, 4);
}

std::string binaryText(const MeshDocument& document, const StlLayout* layout) {
  std::string header = layout ? layout->header : "Written by arap";
  header.resize(80, '\0');
  std::string out = header;
  const auto count = static_cast<std::uint32_t>(document.triangleCount());
  char bytes[4];
  std::memcpy(bytes, &count, 4);
  out.append(bytes, 4);
  out.reserve(84 + 50 * static_cast<std::size_t>(count));
  const bool attributes = layout && layout->attributes.size() == count;
  for (Eigen::Index t = 0; t < document.triangles.rows(); ++t) {
    const Eigen::Vector3d normal = triangleNormal(document, t);
    for (int k = 0; k < 3; ++k) appendFloat(out, normal[k]);
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) appendFloat(out, document.positions(document.triangles(t, c), k));
    }
    const std::uint16_t attribute = attributes ? layout->attributes[t] : 0;
    out += static_cast<char>(attribute & 0xff);
    out += static_cast<char>(attribute >> 8);
  }
  return out;
}

std::string asciiText(const MeshDocument& document, const std::string& name) {
  std::string out = "solid " + name + "\n";
  for (Eigen::Index t = 0; t < document.triangles.rows(); ++t) {
    out += "  facet normal";
    appendRow(out, triangleNormal(document, t).transpose(), true);
    out += "\n    outer loop\n";
    for (int c = 0; c < 3; ++c) {
      out += "      vertex";
      appendRow(out, document.positions.row(document.triangles(t, c)), true);
      out += '\n';
    }
    out += "    endloop\n  endfacet\n";
  }
  return out + "endsolid " + name + "\n";
}

}  // namespace

std::string stlText(const MeshDocument& document) {
  const StlLayout* layout = document.layout ? std::get_if<StlLayout>(&document.layout->details) : nullptr;
  if (layout && !layout->binary) return asciiText(document, layout->header);
  return binaryText(document, layout);
}

}  // namespace arap
