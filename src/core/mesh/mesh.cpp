#include "arap/mesh.h"

namespace arap {

double boundingBoxDiagonal(const Positions& positions) {
  if (positions.rows() == 0) return 0.0;
  return (positions.colwise().maxCoeff() - positions.colwise().minCoeff()).norm();
}

}  // namespace arap
