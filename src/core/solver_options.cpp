#include "arap/solver_options.h"

#include <array>
#include <utility>

namespace arap {
namespace {

template <typename Enum, std::size_t N>
std::optional<Enum> parseName(std::string_view name, const std::array<std::pair<Enum, std::string_view>, N>& names) {
  for (const auto& [value, spelling] : names) {
    if (spelling == name) return value;
  }
  return std::nullopt;
}

template <typename Enum, std::size_t N>
std::string_view nameOf(Enum value, const std::array<std::pair<Enum, std::string_view>, N>& names) {
  for (const auto& [candidate, spelling] : names) {
    if (candidate == value) return spelling;
  }
  return "unknown";
}

constexpr std::array<std::pair<Backend, std::string_view>, 2> kBackendNames{
    {{Backend::LU, "lu"}, {Backend::Cholesky, "cholesky"}}};
constexpr std::array<std::pair<Weighting, std::string_view>, 3> kWeightingNames{
    {{Weighting::Cotangent, "cotangent"}, {Weighting::Clamped, "clamped"}, {Weighting::Uniform, "uniform"}}};
constexpr std::array<std::pair<Energy, std::string_view>, 2> kEnergyNames{
    {{Energy::Spokes, "spokes"}, {Energy::SpokesAndRims, "spokes-and-rims"}}};

}  // namespace

std::string_view toString(Backend backend) { return nameOf(backend, kBackendNames); }
std::string_view toString(Weighting weights) { return nameOf(weights, kWeightingNames); }
std::string_view toString(Energy energy) { return nameOf(energy, kEnergyNames); }

std::optional<Backend> parseBackend(std::string_view name) { return parseName(name, kBackendNames); }
std::optional<Weighting> parseWeighting(std::string_view name) { return parseName(name, kWeightingNames); }
std::optional<Energy> parseEnergy(std::string_view name) { return parseName(name, kEnergyNames); }

}  // namespace arap
