#pragma once
// A handle group's transform as Python gives it (a numpy array, a list of lists, anything numpy reads), checked
// here so that a wrong shape or a value that is not a matrix is an InputError naming the group and what was found.

#include <pybind11/pybind11.h>

#include <cstddef>

#include "arap/constraints.h"

namespace arap::python {

/// The motion x -> A x + t of `transform`, a 4 by 4 (its last row 0 0 0 1) or 3 by 4 matrix [A | t] of finite
/// numbers, of the handle group `handles[group]`. Throws InputError naming the group and the shape or the type found
/// ("handles[0]: a transform is a 4 by 4 or 3 by 4 matrix, but this one is 3 by 3."). Needs the GIL.
HandleMotion motionOf(pybind11::handle transform, std::size_t group);

}  // namespace arap::python
