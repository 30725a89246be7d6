#include "arap/mesh_document.h"

#include <stdexcept>
#include <string>

namespace arap {

const char* extensionOf(MeshFormat format) {
  switch (format) {
    case MeshFormat::Off:
      return ".off";
    case MeshFormat::Obj:
      return ".obj";
    case MeshFormat::Ply:
      return ".ply";
    case MeshFormat::Stl:
      return ".stl";
  }
  return "";
}

Triangles fanCorners(const std::vector<int>& faceStarts) {
  const int faceCount = static_cast<int>(faceStarts.size()) - 1;
  Triangles corners(faceStarts.back() - 2 * faceCount, 3);
  Eigen::Index t = 0;
  for (int f = 0; f < faceCount; ++f) {
    for (int c = faceStarts[f] + 1; c + 1 < faceStarts[f + 1]; ++c) corners.row(t++) << faceStarts[f], c, c + 1;
  }
  return corners;
}

MeshDocument fromTriangles(const Positions& positions, const Triangles& triangles) {
  MeshDocument document;
  document.positions = positions;
  document.triangles = triangles;
  const auto count = static_cast<int>(triangles.rows());
  document.faceStarts.resize(static_cast<std::size_t>(count) + 1);
  document.cornerVertices.resize(3 * static_cast<std::size_t>(count));
  document.triangleFaces.resize(static_cast<std::size_t>(count));
  for (int f = 0; f < count; ++f) {
    document.faceStarts[f + 1] = 3 * (f + 1);
    for (int k = 0; k < 3; ++k) document.cornerVertices[3 * f + k] = triangles(f, k);
    document.triangleFaces[f] = f;
  }
  return document;
}

void applyDeformation(MeshDocument& document, const Positions& positions,
                      const std::vector<Eigen::Matrix3d>& rotations) {
  const auto vertexCount = static_cast<std::size_t>(document.vertexCount());
  const bool rotationsFit = rotations.size() == vertexCount || (rotations.empty() && !document.storesNormals());
  if (static_cast<std::size_t>(positions.rows()) != vertexCount || !rotationsFit) {
    throw std::invalid_argument("applyDeformation: the document has " + std::to_string(vertexCount) +
                                " vertices, but " + std::to_string(positions.rows()) + " positions and " +
                                std::to_string(rotations.size()) + " rotations were given.");
  }
  document.positions = positions;
  for (Eigen::Index v = 0; v < document.vertexNormals.rows(); ++v) {
    document.vertexNormals.row(v) = (rotations[v] * document.vertexNormals.row(v).transpose()).transpose();
  }
  if (document.cornerNormals.empty()) return;
  // A corner normal shared by several vertices (a flat region written with one `vn`) is turned by each corner's
  // vertex; their mean, rescaled to the stored length, keeps the artist's smoothing where the shape bends smoothly.
  const Eigen::MatrixX3d rest = document.normals;
  Eigen::MatrixX3d sum = Eigen::MatrixX3d::Zero(rest.rows(), 3);
  std::vector<bool> used(static_cast<std::size_t>(rest.rows()), false);
  for (std::size_t c = 0; c < document.cornerNormals.size(); ++c) {
    const int n = document.cornerNormals[c];
    if (n < 0) continue;
    used[n] = true;
    sum.row(n) += (rotations[document.cornerVertices[c]] * rest.row(n).transpose()).transpose();
  }
  for (Eigen::Index n = 0; n < rest.rows(); ++n) {
    const double length = sum.row(n).norm();
    if (!used[n] || length == 0.0) continue;  // Unused, or turned to nothing: kept as stored.
    document.normals.row(n) = sum.row(n) * (rest.row(n).norm() / length);
  }
}

}  // namespace arap
