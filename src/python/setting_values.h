#pragma once
// The solver's settings as Python sees them: int for a count, float for a number, str for a choice, each with the
// default of the settings table (arap/solver_options.h), so that no default is written twice.

#include <pybind11/pybind11.h>

#include <string>

#include "arap/solver_options.h"

namespace arap::python {

/// `text`, a value of `setting` as the settings table writes it ("1000", "0.0001", "lbfgs"), as a Python int, float
/// or str.
pybind11::object valueOf(const SolverSetting& setting, const std::string& text);

/// Every setting of `options`, keyed as the table names them, in its order.
pybind11::dict settingsOf(const SolverOptions& options);

/// The keyword argument `key` of the settings table, with the table's default (as Python writes it in signatures).
/// Throws std::logic_error for a key the table does not have.
pybind11::arg_v settingArgument(const char* key);

/// The text of a count and of a number as the command line takes it: Python's int, and its shortest float that
/// reads back exactly ("1e-06", "0.0001"), so that a value checked by the table is the value given.
std::string settingText(int count);
std::string settingText(double number);

}  // namespace arap::python
