#include "solver_domain.h"

#include <algorithm>
#include <numeric>

namespace arap {
namespace {

// The sorted domain is found by scanning the whole mesh once the cells are over 1 / kScanBelowShare of its vertices.
constexpr std::size_t kScanBelowShare = 8;

}  // namespace

CompressedRows incidentElements(const Elements& elements, int vertexCount) {
  CompressedRows rows;
  rows.offsets.assign(static_cast<std::size_t>(vertexCount) + 1, 0);
  for (Eigen::Index f = 0; f < elements.rows(); ++f) {
    for (Eigen::Index k = 0; k < elements.cols(); ++k) ++rows.offsets[elements(f, k) + 1];
  }
  std::partial_sum(rows.offsets.begin(), rows.offsets.end(), rows.offsets.begin());
  rows.items.resize(static_cast<std::size_t>(rows.offsets.back()));
  std::vector<int> next(rows.offsets.begin(), rows.offsets.end() - 1);
  for (Eigen::Index f = 0; f < elements.rows(); ++f) {
    for (Eigen::Index k = 0; k < elements.cols(); ++k) rows.items[next[elements(f, k)]++] = static_cast<int>(f);
  }
  return rows;
}

SolveDomain findSolveDomain(const std::vector<int>& movable, const Elements& elements,
                            const CompressedRows& vertexElements, std::vector<char>& mark) {
  constexpr char kCell = 1, kRing = 2;
  SolveDomain domain;
  const Eigen::Index corners = elements.cols();
  // Cells: the movable vertices and every corner of their elements.
  for (const int v : movable) {
    if (mark[v] == 0) domain.cells.push_back(v);
    mark[v] = kCell;
    for (int p = vertexElements.offsets[v]; p < vertexElements.offsets[v + 1]; ++p) {
      for (Eigen::Index k = 0; k < corners; ++k) {
        const int corner = elements(vertexElements.items[p], k);
        if (mark[corner] == 0) domain.cells.push_back(corner);
        mark[corner] = kCell;
      }
    }
  }
  // Elements: every one incident to a cell; their corners outside the cells form the ring. Sorted by a scan of the
  // mesh when the cells are a large part of it (sorting the 1.2M references to the triangles of the 200K bar's
  // cells took about 90 ms), else by sorting what the cells reach.
  const bool scan = domain.cells.size() * kScanBelowShare > mark.size();
  if (scan) {
    domain.cells.clear();
    for (int v = 0; v < static_cast<int>(mark.size()); ++v) {
      if (mark[v] == kCell) domain.cells.push_back(v);
    }
    for (Eigen::Index f = 0; f < elements.rows(); ++f) {
      bool touchesACell = false;
      for (Eigen::Index k = 0; k < corners; ++k) touchesACell = touchesACell || mark[elements(f, k)] == kCell;
      if (!touchesACell) continue;
      domain.elements.push_back(static_cast<int>(f));
      for (Eigen::Index k = 0; k < corners; ++k) {
        const int corner = elements(f, k);
        if (mark[corner] == 0) {
          domain.ring.push_back(corner);
          mark[corner] = kRing;
        }
      }
    }
  } else {
    std::sort(domain.cells.begin(), domain.cells.end());
    for (const int v : domain.cells) {
      for (int p = vertexElements.offsets[v]; p < vertexElements.offsets[v + 1]; ++p) {
        const int f = vertexElements.items[p];
        domain.elements.push_back(f);
        for (Eigen::Index k = 0; k < corners; ++k) {
          const int corner = elements(f, k);
          if (mark[corner] == 0) {
            domain.ring.push_back(corner);
            mark[corner] = kRing;
          }
        }
      }
    }
    std::sort(domain.elements.begin(), domain.elements.end());
    domain.elements.erase(std::unique(domain.elements.begin(), domain.elements.end()), domain.elements.end());
  }
  std::sort(domain.ring.begin(), domain.ring.end());
  for (const int v : domain.cells) mark[v] = 0;
  for (const int v : domain.ring) mark[v] = 0;
  return domain;
}

}  // namespace arap
