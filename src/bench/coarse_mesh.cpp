#include "coarse_mesh.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace arap::bench {
namespace {

using OmMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// Forbids collapsing a constrained vertex into one outside its group (−1: free, 0: stable, g + 1: handle group g).
template <class MeshT>
class ModGroupT : public OpenMesh::Decimater::ModBaseT<MeshT> {
 public:
  DECIMATING_MODULE(ModGroupT, MeshT, Group);
  explicit ModGroupT(MeshT& mesh) : Base(mesh, true) {}
  void setGroups(const std::vector<int>* groups) { groups_ = groups; }
  float collapse_priority(const CollapseInfo& ci) override {
    const int from = (*groups_)[ci.v0.idx()], to = (*groups_)[ci.v1.idx()];
    return from >= 0 && from != to ? Base::ILLEGAL_COLLAPSE : Base::LEGAL_COLLAPSE;
  }

 private:
  const std::vector<int>* groups_ = nullptr;
};

std::vector<int> constraintGroups(const Constraints& constraints, int vertexCount) {
  std::vector<int> groups(static_cast<std::size_t>(vertexCount), -1);
  for (const int v : constraints.stable) groups[v] = 0;
  for (std::size_t g = 0; g < constraints.handles.size(); ++g) {
    for (const int v : constraints.handles[g].vertices) groups[v] = static_cast<int>(g) + 1;
  }
  return groups;
}

// Decimates (rest, triangles) to about `target` vertices into `mesh` (empty before), whose vertex v is the input's v;
// the removed vertices and faces are marked deleted.
void collapseEdges(const Positions& rest, const Triangles& triangles, const std::vector<int>& groups, int target,
                   OmMesh& mesh) {
  std::vector<OmMesh::VertexHandle> handles(static_cast<std::size_t>(rest.rows()));
  for (Eigen::Index v = 0; v < rest.rows(); ++v) {
    handles[v] = mesh.add_vertex(OmMesh::Point(rest(v, 0), rest(v, 1), rest(v, 2)));
  }
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    mesh.add_face(handles[triangles(f, 0)], handles[triangles(f, 1)], handles[triangles(f, 2)]);
  }
  mesh.request_face_normals();  // The normal-flipping module's; without them OpenMesh complains and computes them.
  mesh.update_face_normals();
  // The decimater requests the status flags and releases them when it goes; ours keep them for the caller.
  mesh.request_vertex_status();
  mesh.request_edge_status();
  mesh.request_face_status();
  OpenMesh::Decimater::DecimaterT<OmMesh> decimater(mesh);
  OpenMesh::Decimater::ModQuadricT<OmMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<OmMesh>::Handle flipping;
  OpenMesh::Decimater::ModAspectRatioT<OmMesh>::Handle aspect;
  ModGroupT<OmMesh>::Handle keepGroups;
  decimater.add(quadric);
  decimater.add(flipping);
  decimater.add(aspect);
  decimater.add(keepGroups);
  decimater.module(quadric).unset_max_err();
  decimater.module(aspect).set_aspect_ratio(10);
  decimater.module(keepGroups).setGroups(&groups);
  decimater.initialize();
  decimater.decimate_to(static_cast<std::size_t>(target));
}

// For each fine vertex, the coarse vertex nearest along the fine mesh's edges (a Dijkstra search from all of them).
std::vector<int> nearestKept(const Positions& rest, const Triangles& triangles, const std::vector<int>& kept) {
  const auto n = static_cast<std::size_t>(rest.rows());
  std::vector<std::vector<int>> adjacent(n);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      adjacent[triangles(f, k)].push_back(triangles(f, (k + 1) % 3));
      adjacent[triangles(f, (k + 1) % 3)].push_back(triangles(f, k));
    }
  }
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  std::vector<int> nearest(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (std::size_t c = 0; c < kept.size(); ++c) {
    distance[kept[c]] = 0;
    nearest[kept[c]] = static_cast<int>(c);
    queue.push({0.0, kept[c]});
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v]) continue;
    for (const int w : adjacent[v]) {
      const double through = d + (rest.row(v) - rest.row(w)).norm();
      if (through < distance[w]) {
        distance[w] = through;
        nearest[w] = nearest[v];
        queue.push({through, w});
      }
    }
  }
  return nearest;
}

// The fine constraints on the kept vertices (`coarseOf`: fine → coarse vertex or −1); each handle keeps turning
// about its fine centroid.
Constraints keptConstraints(const Constraints& constraints, const Positions& rest, const std::vector<int>& coarseOf) {
  Constraints kept;
  for (std::size_t i = 0; i < constraints.stable.size(); ++i) {
    const int c = coarseOf[constraints.stable[i]];
    if (c < 0) continue;
    kept.stable.push_back(c);
    if (!constraints.stablePositions.empty()) kept.stablePositions.push_back(constraints.stablePositions[i]);
  }
  for (const HandleGroup& group : constraints.handles) {
    HandleGroup coarse;
    coarse.motion = group.motion;
    if (!coarse.motion.center) coarse.motion.center = startCentroid(group, rest);
    for (std::size_t k = 0; k < group.vertices.size(); ++k) {
      const int c = coarseOf[group.vertices[k]];
      if (c < 0) continue;
      coarse.vertices.push_back(c);
      if (!group.startPositions.empty()) coarse.startPositions.push_back(group.startPositions[k]);
    }
    kept.handles.push_back(coarse);
  }
  return kept;
}

}  // namespace

CoarseMesh decimate(const Positions& rest, const Triangles& triangles, const Constraints& constraints, int target) {
  const auto n = static_cast<int>(rest.rows());
  OmMesh mesh;
  collapseEdges(rest, triangles, constraintGroups(constraints, n), target, mesh);
  CoarseMesh coarse;
  std::vector<int> coarseOf(static_cast<std::size_t>(n), -1);
  for (const auto v : mesh.vertices()) {
    if (mesh.status(v).deleted()) continue;
    coarseOf[v.idx()] = static_cast<int>(coarse.kept.size());
    coarse.kept.push_back(v.idx());
  }
  coarse.rest.resize(static_cast<Eigen::Index>(coarse.kept.size()), 3);
  for (std::size_t c = 0; c < coarse.kept.size(); ++c) coarse.rest.row(c) = rest.row(coarse.kept[c]);
  std::vector<Eigen::Vector3i> faces;
  for (const auto f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    Eigen::Vector3i corners;
    int k = 0;
    for (const auto v : mesh.fv_range(f)) corners[k++] = coarseOf[v.idx()];
    faces.push_back(corners);
  }
  coarse.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) coarse.triangles.row(f) = faces[f].transpose();
  coarse.nearest = nearestKept(rest, triangles, coarse.kept);
  coarse.constraints = keptConstraints(constraints, rest, coarseOf);
  return coarse;
}

Positions prolong(const Positions& fineRest, const CoarseMesh& coarse, const ArapSolver& coarseSolver) {
  const Positions& shape = coarseSolver.positions();
  const std::vector<Eigen::Matrix3d> rotations = coarseSolver.fittedRotations(shape);
  Positions out(fineRest.rows(), 3);
  for (Eigen::Index v = 0; v < fineRest.rows(); ++v) {
    const int c = coarse.nearest[v];
    const Eigen::Vector3d offset = (fineRest.row(v) - coarse.rest.row(c)).transpose();
    out.row(v) = shape.row(c) + (rotations[c] * offset).transpose();
  }
  return out;
}

}  // namespace arap::bench
