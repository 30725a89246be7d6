#pragma once
/// The exception types that cross the library's public boundary. Each `what()` is a whole sentence that names
/// the file (or object), the place and the problem.

#include <stdexcept>
#include <string>

namespace arap {

/// Bad input: a mesh, scene or selection file, or constraints that cannot be used. The CLI exits with code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numerical failure, such as a factorization that breaks down. The CLI exits with code 3.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A result that could not be written (no permission, no space, a directory in the way, the input file as the
/// target). The previous file, if any, is left untouched. The CLI exits with code 2.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace arap
