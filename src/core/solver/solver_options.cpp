#include "arap/solver_options.h"

#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <utility>

#include "arap/errors.h"

namespace arap {
namespace {

template <typename Enum, std::size_t N>
using Names = std::array<std::pair<Enum, std::string_view>, N>;

template <typename Enum, std::size_t N>
std::string_view nameOf(Enum value, const Names<Enum, N>& names) {
  for (const auto& [candidate, spelling] : names) {
    if (candidate == value) return spelling;
  }
  return "unknown";
}

constexpr Names<Backend, 2> kBackendNames{{{Backend::Cholesky, "cholesky"}, {Backend::LU, "lu"}}};
constexpr Names<Weighting, 3> kWeightingNames{
    {{Weighting::Cotangent, "cotangent"}, {Weighting::Clamped, "clamped"}, {Weighting::Uniform, "uniform"}}};
constexpr Names<Energy, 4> kEnergyNames{{{Energy::SpokesAndRims, "spokes-and-rims"},
                                         {Energy::Spokes, "spokes"},
                                         {Energy::Elements, "elements"},
                                         {Energy::SmoothedRotations, "smoothed-rotations"}}};
constexpr Names<Acceleration, 3> kAccelerationNames{
    {{Acceleration::Lbfgs, "lbfgs"}, {Acceleration::Anderson, "anderson"}, {Acceleration::None, "none"}}};

// The shortest decimal text that reads back as exactly `value` ("0.0001", not "0.00010000000000000000479").
std::string shortestText(double value) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

// The whole of `text` as a number, or nullopt.
std::optional<double> numberIn(std::string_view text) {
  const std::string copy(text);
  // Decimal only: strtod would also take "0x1p3", "inf" and leading blanks.
  if (copy.empty() || copy.find_first_not_of("0123456789+-.eE") != std::string::npos) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || errno == ERANGE) return std::nullopt;
  return value;
}

SolverSetting countSetting(std::string_view key, int SolverOptions::*field, std::string_view summary) {
  SolverSetting setting;
  setting.key = key;
  setting.kind = SettingKind::Count;
  setting.summary = summary;
  setting.get = [field](const SolverOptions& options) { return std::to_string(options.*field); };
  setting.set = [field](SolverOptions& options, std::string_view text) {
    options.*field = static_cast<int>(*numberIn(text));
  };
  return setting;
}

SolverSetting numberSetting(std::string_view key, double SolverOptions::*field, std::string_view summary) {
  SolverSetting setting;
  setting.key = key;
  setting.kind = SettingKind::Number;
  setting.summary = summary;
  setting.get = [field](const SolverOptions& options) { return shortestText(options.*field); };
  setting.set = [field](SolverOptions& options, std::string_view text) { options.*field = *numberIn(text); };
  return setting;
}

template <typename Enum, std::size_t N>
SolverSetting choiceSetting(std::string_view key, Enum SolverOptions::*field, const Names<Enum, N>& names,
                            std::string_view summary) {
  SolverSetting setting;
  setting.key = key;
  setting.kind = SettingKind::Choice;
  setting.summary = summary;
  for (const auto& [value, name] : names) setting.choices.push_back(name);
  setting.get = [field, &names](const SolverOptions& options) { return std::string(nameOf(options.*field, names)); };
  setting.set = [field, &names](SolverOptions& options, std::string_view text) {
    for (const auto& [value, name] : names) {
      if (name == text) options.*field = value;
    }
  };
  return setting;
}

}  // namespace

std::string_view toString(Backend backend) { return nameOf(backend, kBackendNames); }
std::string_view toString(Weighting weights) { return nameOf(weights, kWeightingNames); }
std::string_view toString(Energy energy) { return nameOf(energy, kEnergyNames); }
std::string_view toString(Acceleration acceleration) { return nameOf(acceleration, kAccelerationNames); }

std::string SolverSetting::flag() const {
  std::string text = "--" + std::string(key);
  for (char& c : text) {
    if (c == '_') c = '-';
  }
  return text;
}

std::string SolverSetting::placeholder() const {
  switch (kind) {
    case SettingKind::Count:
      return "N";
    case SettingKind::Number:
      return "T";
    case SettingKind::Choice:
      break;
  }
  std::string text;
  for (const auto& name : choices) text += (text.empty() ? "" : "|") + std::string(name);
  return text;
}

std::string SolverSetting::defaultValue() const { return get(SolverOptions{}); }

std::optional<std::string> SolverSetting::check(std::string_view text) const {
  const std::string found = "\"" + std::string(text) + "\"";
  if (kind == SettingKind::Choice) {
    for (const auto& name : choices) {
      if (name == text) return std::nullopt;
    }
    return "unknown " + std::string(key) + " " + found + "; expected " + listedAsSentence(choices);
  }
  const std::optional<double> value = numberIn(text);
  if (kind == SettingKind::Count) {
    if (!value || *value != std::floor(*value) || *value > std::numeric_limits<int>::max()) {
      return "expected an integer >= 0, found " + found;
    }
    if (*value < 0) return std::string(key) + " is " + std::string(text) + "; expected an integer >= 0";
    return std::nullopt;
  }
  if (!value || !std::isfinite(*value)) return "expected a finite number, found " + found;
  if (*value < 0) return std::string(key) + " is " + std::string(text) + "; expected a number >= 0";
  return std::nullopt;
}

const std::vector<SolverSetting>& solverSettings() {
  static const std::vector<SolverSetting> table = {
      countSetting("max_iterations", &SolverOptions::maxIterations,
                   "Iteration cap of a solve; a solve that reaches it says so in a warning."),
      numberSetting("tolerance", &SolverOptions::tolerance,
                    "Converged means within this fraction of the bounding-box diagonal of the settled shape (as "
                    "estimated); 0 runs exactly the iteration cap."),
      choiceSetting("acceleration", &SolverOptions::acceleration, kAccelerationNames,
                    "lbfgs: L-BFGS on the ARAP energy, preconditioned by the factored Laplacian (for "
                    "smoothed-rotations, Anderson); anderson: Anderson acceleration of the rotations from step to "
                    "step; none: the plain local/global iteration, step for step as libigl and CGAL iterate."),
      choiceSetting("energy", &SolverOptions::energy, kEnergyNames,
                    "The rigid cells: spokes-and-rims (every edge of a vertex's triangles, Chao et al. 2010), "
                    "spokes (the vertex's own edges, Sorkine & Alexa 2007), elements (each triangle, with a "
                    "rotation of its own, as libigl's elements energy) or smoothed-rotations (the spokes, with each "
                    "rotation pulled towards its neighbours', as CGAL's SRE_ARAP)."),
      numberSetting("rotation_smoothness", &SolverOptions::rotationSmoothness,
                    "α of smoothed-rotations, as in CGAL: each rotation is pulled towards each neighbour's with "
                    "weight α × the mesh's area / the vertex's valence; larger is smoother, 0 is the spokes."),
      choiceSetting("weights", &SolverOptions::weights, kWeightingNames,
                    "Edge weights: cotangent (½(cot α + cot β), negatives kept, as libigl), clamped (each "
                    "half-cotangent clamped at 0, as CGAL) or uniform (1)."),
      choiceSetting("backend", &SolverOptions::backend, kBackendNames,
                    "Factorization of the global step: cholesky (a supernodal Cholesky on CHOLMOD's analysis, or "
                    "Eigen's simplicial LDLᵀ without libsuitesparse-dev) or lu (Eigen's SparseLU)."),
  };
  return table;
}

const SolverSetting* findSolverSetting(std::string_view key) {
  for (const SolverSetting& setting : solverSettings()) {
    if (setting.key == key) return &setting;
  }
  return nullptr;
}

void applySolverSetting(SolverOptions& options, std::string_view key, std::string_view text) {
  const SolverSetting* setting = findSolverSetting(key);
  if (!setting) {
    std::vector<std::string_view> keys;
    for (const SolverSetting& known : solverSettings()) keys.push_back(known.key);
    throw InputError("There is no solver setting \"" + std::string(key) + "\"; the settings are " +
                     listedAsSentence(keys) + ".");
  }
  if (const auto problem = setting->check(text)) {
    throw InputError("The solver setting " + std::string(key) + ": " + *problem + ".");
  }
  setting->set(options, text);
}

std::string listedAsSentence(const std::vector<std::string_view>& names, std::string_view conjunction) {
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) text += k + 1 == names.size() ? " " + std::string(conjunction) + " " : ", ";
    text += names[k];
  }
  return text;
}

}  // namespace arap
