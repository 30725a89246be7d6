#pragma once
// What the CGAL peers share: CGAL's Surface_mesh over double points, read with CGAL's own OFF reader (which keeps
// the file's vertex order, so that vertex i of the Surface_mesh is vertex i of the case), and its positions.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <filesystem>
#include <string>

#include "arap/errors.h"
#include "arap/mesh.h"

namespace arap::bench {

using CgalPoint = CGAL::Simple_cartesian<double>::Point_3;
using CgalSurfaceMesh = CGAL::Surface_mesh<CgalPoint>;
using CgalVertex = CgalSurfaceMesh::Vertex_index;

/// The mesh at `path`, read by CGAL; throws InputError naming the file when CGAL cannot read it or it has no face.
inline CgalSurfaceMesh readCgalSurfaceMesh(const std::filesystem::path& path) {
  CgalSurfaceMesh mesh;
  if (!CGAL::IO::read_OFF(path.string(), mesh) || mesh.number_of_faces() == 0) {
    throw InputError(path.string() + ": CGAL could not read the mesh as a Surface_mesh.");
  }
  return mesh;
}

/// The positions of `mesh`'s vertices (#V by 3), in its vertex order.
inline Positions positionsOf(const CgalSurfaceMesh& mesh) {
  Positions result(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  for (const CgalVertex v : mesh.vertices()) {
    const CgalPoint& p = mesh.point(v);
    result.row(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
  }
  return result;
}

}  // namespace arap::bench
