#include "setting_values.h"

#include <stdexcept>

namespace py = pybind11;

namespace arap::python {

py::object valueOf(const SolverSetting& setting, const std::string& text) {
  switch (setting.kind) {
    case SettingKind::Count:
      return py::int_(py::str(text));
    case SettingKind::Number:
      return py::float_(py::str(text));
    case SettingKind::Choice:
      break;
  }
  return py::str(text);
}

py::dict settingsOf(const SolverOptions& options) {
  py::dict settings;
  for (const SolverSetting& setting : solverSettings()) {
    settings[py::str(std::string(setting.key))] = valueOf(setting, setting.get(options));
  }
  return settings;
}

py::arg_v settingArgument(const char* key) {
  const SolverSetting* setting = findSolverSetting(key);
  if (!setting) throw std::logic_error(std::string("The settings table has no setting \"") + key + "\".");
  return py::arg(key) = valueOf(*setting, setting->defaultValue());
}

std::string settingText(int count) { return std::to_string(count); }

std::string settingText(double number) { return py::repr(py::float_(number)); }

}  // namespace arap::python
