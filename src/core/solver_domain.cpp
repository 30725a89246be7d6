#include "solver_domain.h"

#include <algorithm>
#include <numeric>

namespace arap {

CompressedRows incidentFaces(const Triangles& triangles, int vertexCount) {
  CompressedRows rows;
  rows.offsets.assign(static_cast<std::size_t>(vertexCount) + 1, 0);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) ++rows.offsets[triangles(f, k) + 1];
  }
  std::partial_sum(rows.offsets.begin(), rows.offsets.end(), rows.offsets.begin());
  rows.items.resize(static_cast<std::size_t>(rows.offsets.back()));
  std::vector<int> next(rows.offsets.begin(), rows.offsets.end() - 1);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) rows.items[next[triangles(f, k)]++] = static_cast<int>(f);
  }
  return rows;
}

SolveDomain findSolveDomain(const std::vector<int>& movable, const Triangles& triangles,
                            const CompressedRows& vertexFaces, std::vector<char>& mark) {
  SolveDomain domain;
  // Cells: the movable vertices and every corner of their triangles.
  for (const int v : movable) {
    if (mark[v] == 0) domain.cells.push_back(v);
    mark[v] = 1;
    for (int p = vertexFaces.offsets[v]; p < vertexFaces.offsets[v + 1]; ++p) {
      for (int k = 0; k < 3; ++k) {
        const int corner = triangles(vertexFaces.items[p], k);
        if (mark[corner] == 0) domain.cells.push_back(corner);
        mark[corner] = 1;
      }
    }
  }
  std::sort(domain.cells.begin(), domain.cells.end());
  // Triangles: every one incident to a cell; their corners outside the cells form the ring.
  for (const int v : domain.cells) {
    for (int p = vertexFaces.offsets[v]; p < vertexFaces.offsets[v + 1]; ++p) {
      const int f = vertexFaces.items[p];
      domain.triangles.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const int corner = triangles(f, k);
        if (mark[corner] == 0) {
          domain.ring.push_back(corner);
          mark[corner] = 1;
        }
      }
    }
  }
  std::sort(domain.triangles.begin(), domain.triangles.end());
  domain.triangles.erase(std::unique(domain.triangles.begin(), domain.triangles.end()), domain.triangles.end());
  std::sort(domain.ring.begin(), domain.ring.end());
  for (const int v : domain.cells) mark[v] = 0;
  for (const int v : domain.ring) mark[v] = 0;
  return domain;
}

}  // namespace arap
