#include "vertex_order.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>

namespace arap {
namespace {

// The 21 low bits of x, spread to every third bit.
std::uint64_t spreadBits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffff;
  x = (x | x << 16) & 0x1f0000ff0000ff;
  x = (x | x << 8) & 0x100f00f00f00f00f;
  x = (x | x << 4) & 0x10c30c30c30c30c3;
  x = (x | x << 2) & 0x1249249249249249;
  return x;
}

}  // namespace

std::vector<int> spatialOrder(const Positions& positions) {
  const auto count = static_cast<int>(positions.rows());
  std::vector<int> order(static_cast<std::size_t>(count));
  std::iota(order.begin(), order.end(), 0);
  if (count == 0) return order;
  const Eigen::RowVector3d lowest = positions.colwise().minCoeff();
  const Eigen::RowVector3d extent = positions.colwise().maxCoeff() - lowest;
  const double cells = static_cast<double>((1 << 21) - 1);
  std::vector<std::pair<std::uint64_t, int>> keyed(static_cast<std::size_t>(count));
  for (int v = 0; v < count; ++v) {
    std::uint64_t key = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double unit = extent(axis) > 0 ? (positions(v, axis) - lowest(axis)) / extent(axis) : 0.0;
      key |= spreadBits(static_cast<std::uint64_t>(unit * cells)) << axis;
    }
    keyed[v] = {key, v};
  }
  std::sort(keyed.begin(), keyed.end());  // Ties by vertex index: the order is deterministic.
  for (int k = 0; k < count; ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace arap
