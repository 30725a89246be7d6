#include "case_files.h"

#include <fstream>
#include <iomanip>
#include <limits>
#include <stdexcept>
#include <string>

#include "arap/atomic_file.h"
#include "arap/errors.h"

namespace arap::bench {
namespace {

// Enough digits that reading back gives the same doubles.
constexpr int kRoundTripDigits = std::numeric_limits<double>::max_digits10;

std::ifstream openForReading(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open the file for reading.");
  return in;
}

long readCount(std::istream& in, const std::filesystem::path& path) {
  long count = -1;
  if (!(in >> count) || count < 0) {
    throw InputError(path.string() + ": line 1: expected the number of rows, a whole number that is not negative.");
  }
  return count;
}

[[noreturn]] void failRow(const std::filesystem::path& path, long row, const char* expected) {
  throw InputError(path.string() + ": line " + std::to_string(row + 2) + ": expected " + expected +
                   " (the file may be truncated).");
}

}  // namespace

void writeConstraintTargets(const std::filesystem::path& path, const ConstraintTargets& constraints) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << std::setprecision(kRoundTripDigits) << constraints.ids.size() << '\n';
    for (std::size_t r = 0; r < constraints.ids.size(); ++r) {
      const auto row = static_cast<Eigen::Index>(r);
      out << constraints.ids[r] << ' ' << constraints.targets(row, 0) << ' ' << constraints.targets(row, 1) << ' '
          << constraints.targets(row, 2) << '\n';
    }
  });
}

ConstraintTargets readConstraintTargets(const std::filesystem::path& path) {
  std::ifstream in = openForReading(path);
  const long count = readCount(in, path);
  ConstraintTargets result;
  result.ids.resize(static_cast<std::size_t>(count));
  result.targets.resize(count, 3);
  for (long r = 0; r < count; ++r) {
    if (!(in >> result.ids[r] >> result.targets(r, 0) >> result.targets(r, 1) >> result.targets(r, 2))) {
      failRow(path, r, "a vertex id and three coordinates");
    }
  }
  return result;
}

void writePositions(const std::filesystem::path& path, const Positions& positions) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << std::setprecision(kRoundTripDigits) << positions.rows() << '\n';
    for (Eigen::Index v = 0; v < positions.rows(); ++v) {
      out << positions(v, 0) << ' ' << positions(v, 1) << ' ' << positions(v, 2) << '\n';
    }
  });
}

Positions readPositions(const std::filesystem::path& path) {
  std::ifstream in = openForReading(path);
  const long count = readCount(in, path);
  Positions result(count, 3);
  for (long r = 0; r < count; ++r) {
    if (!(in >> result(r, 0) >> result(r, 1) >> result(r, 2))) failRow(path, r, "three coordinates");
  }
  return result;
}

double maxRelativeDistance(const Positions& a, const Positions& b) {
  if (a.rows() != b.rows()) {
    throw std::invalid_argument("maxRelativeDistance: " + std::to_string(a.rows()) + " rows against " +
                                std::to_string(b.rows()) + ".");
  }
  const double diagonal = boundingBoxDiagonal(b);
  const double distance = a.rows() == 0 ? 0.0 : (a - b).rowwise().norm().maxCoeff();
  return diagonal > 0 ? distance / diagonal : distance;
}

}  // namespace arap::bench
