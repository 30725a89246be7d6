#include "solver_domain.h"

#include <algorithm>
#include <numeric>

namespace arap {
namespace {

// The sorted domain is found by scanning the whole mesh once the cells are over 1 / kScanBelowShare of its vertices.
constexpr std::size_t kScanBelowShare = 8;

}  // namespace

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
  constexpr char kCell = 1, kRing = 2;
  SolveDomain domain;
  // Cells: the movable vertices and every corner of their triangles.
  for (const int v : movable) {
    if (mark[v] == 0) domain.cells.push_back(v);
    mark[v] = kCell;
    for (int p = vertexFaces.offsets[v]; p < vertexFaces.offsets[v + 1]; ++p) {
      for (int k = 0; k < 3; ++k) {
        const int corner = triangles(vertexFaces.items[p], k);
        if (mark[corner] == 0) domain.cells.push_back(corner);
        mark[corner] = kCell;
      }
    }
  }
  // Triangles: every one incident to a cell; their corners outside the cells form the ring. Sorted by a scan of the
  // mesh when the cells are a large part of it (sorting the 1.2M references to the triangles of the 200K bar's
  // cells took about 90 ms), else by sorting what the cells reach.
  const bool scan = domain.cells.size() * kScanBelowShare > mark.size();
  if (scan) {
    domain.cells.clear();
    for (int v = 0; v < static_cast<int>(mark.size()); ++v) {
      if (mark[v] == kCell) domain.cells.push_back(v);
    }
    for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
      if (mark[triangles(f, 0)] != kCell && mark[triangles(f, 1)] != kCell && mark[triangles(f, 2)] != kCell) continue;
      domain.triangles.push_back(static_cast<int>(f));
      for (int k = 0; k < 3; ++k) {
        const int corner = triangles(f, k);
        if (mark[corner] == 0) {
          domain.ring.push_back(corner);
          mark[corner] = kRing;
        }
      }
    }
  } else {
    std::sort(domain.cells.begin(), domain.cells.end());
    for (const int v : domain.cells) {
      for (int p = vertexFaces.offsets[v]; p < vertexFaces.offsets[v + 1]; ++p) {
        const int f = vertexFaces.items[p];
        domain.triangles.push_back(f);
        for (int k = 0; k < 3; ++k) {
          const int corner = triangles(f, k);
          if (mark[corner] == 0) {
            domain.ring.push_back(corner);
            mark[corner] = kRing;
          }
        }
      }
    }
    std::sort(domain.triangles.begin(), domain.triangles.end());
    domain.triangles.erase(std::unique(domain.triangles.begin(), domain.triangles.end()), domain.triangles.end());
  }
  std::sort(domain.ring.begin(), domain.ring.end());
  for (const int v : domain.cells) mark[v] = 0;
  for (const int v : domain.ring) mark[v] = 0;
  return domain;
}

}  // namespace arap
