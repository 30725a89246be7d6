#include "handle_transform.h"

#include <pybind11/numpy.h>

#include <Eigen/Core>
#include <string>

#include "arap/errors.h"

namespace py = pybind11;

namespace arap::python {
namespace {

const char* const kExpected = "a transform is a 4 by 4 or 3 by 4 matrix";

// "3 by 3", "a single number", "a vector of 16 numbers", "an array of shape (2, 4, 4)".
std::string shapeOf(const py::array& array) {
  const auto size = [&](py::ssize_t axis) { return std::to_string(array.shape(axis)); };
  switch (array.ndim()) {
    case 0:
      return "a single number";
    case 1:
      return "a vector of " + size(0) + " numbers";
    case 2:
      return size(0) + " by " + size(1);
    default:
      break;
  }
  std::string shape;
  for (py::ssize_t axis = 0; axis < array.ndim(); ++axis) shape += (axis ? ", " : "") + size(axis);
  return "an array of shape (" + shape + ")";
}

}  // namespace

HandleMotion motionOf(py::handle transform, std::size_t group) {
  const std::string where = "handles[" + std::to_string(group) + "]: ";
  const std::string typeName = py::str(py::type::handle_of(transform).attr("__name__"));
  // numpy would read "1.5" as a single number: text is never a matrix.
  if (py::isinstance<py::str>(transform) || py::isinstance<py::bytes>(transform)) {
    throw InputError(where + kExpected + ", but this one is a " + typeName + " (" +
                     std::string(py::repr(transform)) + ").");
  }
  if (transform.is_none()) throw InputError(where + kExpected + ", but this one is None.");
  py::array_t<double, py::array::c_style> array;
  try {
    array = py::array_t<double, py::array::c_style>(
        py::module_::import("numpy").attr("asarray")(transform, py::arg("dtype") = "float64"));
  } catch (py::error_already_set& error) {
    if (!error.matches(PyExc_ValueError) && !error.matches(PyExc_TypeError)) throw;
    // numpy's reason names the shape it found ("inhomogeneous shape after 1 dimensions").
    std::string reason = py::str(error.value());
    while (!reason.empty() && reason.back() == '.') reason.pop_back();
    throw InputError(where + kExpected + " of numbers, but this one is a " + typeName + " that numpy cannot read as "
                     "one (" + reason + ").");
  }
  if (array.ndim() != 2 || array.shape(1) != 4 || (array.shape(0) != 3 && array.shape(0) != 4)) {
    throw InputError(where + kExpected + ", but this one is " + shapeOf(array) + ".");
  }
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>;
  const Eigen::Map<const RowMajor> matrix(array.data(), array.shape(0), 4);
  if (!matrix.allFinite()) throw InputError(where + "the transform has an entry that is not a finite number.");
  if (matrix.rows() == 4 && matrix.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw InputError(where + "the last row of a 4 by 4 transform must be 0 0 0 1.");
  }
  HandleMotion motion;
  motion.linear = matrix.topLeftCorner<3, 3>();
  motion.center = Eigen::Vector3d::Zero();  // x -> A (x - 0) + 0 + t
  motion.translation = matrix.topRightCorner<3, 1>();
  return motion;
}

}  // namespace arap::python
