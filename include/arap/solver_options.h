#pragma once
/// Settings of an ARAP solve, with their names as the CLI and scene files spell them.

#include <optional>
#include <string>
#include <string_view>

namespace arap {

/// How the free block of the Laplacian is factored.
enum class Backend {
  LU,        ///< Eigen::SparseLU, as the original design has it.
  Cholesky,  ///< A sparse Cholesky factorization of the symmetric positive definite free block.
};

/// Edge weights w_ij of the ARAP energy.
enum class Weighting {
  Cotangent,  ///< ½(cot α_ij + cot β_ij), negative values kept (as libigl does).
  Clamped,    ///< Each half-cotangent clamped at 0 before summing (as CGAL does).
  Uniform,    ///< w_ij = 1.
};

/// Which edges make up the rigid cell of a vertex.
enum class Energy {
  Spokes,         ///< The edges incident to the vertex (Sorkine & Alexa 2007).
  SpokesAndRims,  ///< All edges of the triangles incident to the vertex (Chao et al. 2010).
};

/// Parameters of the local/global iteration.
struct SolverOptions {
  int maxIterations = 100;              ///< Iteration cap per solve (>= 0).
  double tolerance = 1e-4;              ///< Stop when no vertex moves more than tolerance × bounding-box diagonal in
                                        ///< an iteration; 0 runs exactly maxIterations.
  Backend backend = Backend::Cholesky;  ///< Factorization of the global step.
  Weighting weights = Weighting::Cotangent;  ///< Edge weights.
  Energy energy = Energy::Spokes;            ///< Rigid cells.
};

/// The lower-case name of a setting ("lu", "cholesky", "cotangent", "clamped", "uniform", "spokes", "spokes-and-rims").
std::string_view toString(Backend backend);
std::string_view toString(Weighting weights);
std::string_view toString(Energy energy);

/// Parses a name written as toString() writes it; std::nullopt for anything else.
std::optional<Backend> parseBackend(std::string_view name);
std::optional<Weighting> parseWeighting(std::string_view name);
std::optional<Energy> parseEnergy(std::string_view name);

}  // namespace arap
