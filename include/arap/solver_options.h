#pragma once
/// Settings of an ARAP solve, and the one table (solverSettings()) from which the command line, the scene and
/// report files, the viewer's panel, `--help` and the README take each setting's name, values, default and meaning.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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

/// What the rigid cells are: a vertex's edges, fitted by its own rotation, or a triangle's.
enum class Energy {
  Spokes,         ///< The edges incident to the vertex (Sorkine & Alexa 2007).
  SpokesAndRims,  ///< All edges of the triangles incident to the vertex (Chao et al. 2010).
  Elements,       ///< Each triangle's three edges, one rotation per triangle (libigl's ARAP_ENERGY_TYPE_ELEMENTS).
  /// The spokes, plus a term that pulls each vertex's rotation towards its neighbours' (Levi & Gotsman 2014,
  /// "Smooth Rotation Enhanced As-Rigid-As-Possible Mesh Animation": CGAL's SRE_ARAP), weighted by
  /// SolverOptions::rotationSmoothness.
  SmoothedRotations,
};

/// How the local/global iteration is sped up.
enum class Acceleration {
  None,  ///< The plain iteration: every step is one local and one global step (the paper's, libigl's, CGAL's).
  /// L-BFGS on the ARAP energy with the factored Laplacian as its initial inverse Hessian; for the smoothed
  /// rotations, whose rotations are the iteration's state rather than a function of the shape, Anderson.
  Lbfgs,
  /// Anderson acceleration of the map from one iteration's rotations to the next's (Peng et al. 2018), each step
  /// kept only when it does not raise the energy.
  Anderson,
};

/// Parameters of the local/global iteration. The defaults hold the rest pose on every mesh (spokes-and-rims cells
/// with cotangent weights have an energy that is never negative, as libigl's default for surfaces) and reach the
/// settled shape in a tenth of the plain iteration's steps or fewer (L-BFGS).
struct SolverOptions {
  int maxIterations = 1000;                        ///< Iteration cap per solve (>= 0).
  double tolerance = 1e-4;                         ///< Converged = within tolerance × bounding-box diagonal of the
                                                   ///< settled shape (estimated); 0 runs exactly maxIterations.
  Acceleration acceleration = Acceleration::Lbfgs;  ///< Speed-up of the iteration.
  Energy energy = Energy::SpokesAndRims;           ///< Rigid cells.
  Weighting weights = Weighting::Cotangent;        ///< Edge weights.
  Backend backend = Backend::Cholesky;             ///< Factorization of the global step.
  /// α of the smoothed-rotations energy, as CGAL's set_sre_arap_alpha means it: vertex i's rotation is pulled
  /// towards each neighbour's with the weight α·A/deg_i (A the mesh's area, deg_i its valence). 0 is the spokes.
  double rotationSmoothness = 0.02;
};

/// The lower-case name of a setting's value ("lu", "cholesky", "cotangent", "spokes-and-rims", "lbfgs", ...).
std::string_view toString(Backend backend);
std::string_view toString(Weighting weights);
std::string_view toString(Energy energy);
std::string_view toString(Acceleration acceleration);

/// What values a setting takes.
enum class SettingKind {
  Count,   ///< An integer >= 0.
  Number,  ///< A finite number >= 0.
  Choice,  ///< One of the setting's names (a JSON string).
};

/// One solver setting, as every front end spells it.
struct SolverSetting {
  std::string_view key;                   ///< Scene and report key, e.g. "max_iterations".
  SettingKind kind = SettingKind::Count;  ///< What values it takes.
  std::vector<std::string_view> choices;  ///< The names a Choice takes, as written.
  std::string_view summary;               ///< What it does: one sentence for --help and the README.
  std::function<std::string(const SolverOptions&)> get;    ///< The value as text ("1000", "0.0001", "lbfgs").
  std::function<void(SolverOptions&, std::string_view)> set;  ///< Sets it from text that check() accepts.

  /// The command-line option: "--" and the key with '-' for '_' ("--max-iterations").
  std::string flag() const;
  /// The value's placeholder in --help and the README: "N", "T" or the choices joined with '|'.
  std::string placeholder() const;
  /// The value in the default SolverOptions, as text.
  std::string defaultValue() const;
  /// Why `text` is not a value of this setting ("expected an integer >= 0, found \"x\""), or nullopt if it is.
  std::optional<std::string> check(std::string_view text) const;
};

/// Every solver setting, in the order --help, the scene writer, the report and the README list them.
const std::vector<SolverSetting>& solverSettings();

/// The setting with `key`, or nullptr.
const SolverSetting* findSolverSetting(std::string_view key);

/// Sets the setting `key` of `options` from `text` as the command line writes it; throws InputError naming the
/// setting and the problem for an unknown key or a value the setting does not take.
void applySolverSetting(SolverOptions& options, std::string_view key, std::string_view text);

/// "a, b or c" (or "a, b and c" with `conjunction` "and"): `names` joined as a sentence lists them.
std::string listedAsSentence(const std::vector<std::string_view>& names, std::string_view conjunction = "or");

}  // namespace arap
