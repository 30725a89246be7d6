#pragma once
// arap.Report: Solver.solve()'s result, the same report `arap deform --report` writes (arap/deform_report.h).

#include <pybind11/pybind11.h>

namespace arap::python {

/// Adds the class Report to `module`: read-only attributes, to_dict() (the CLI's JSON object, parsed from the same
/// text the CLI writes) and a __repr__ a person reads.
void bindReport(pybind11::module_& module);

}  // namespace arap::python
