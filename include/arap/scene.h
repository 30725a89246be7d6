#pragma once
/// The scene file: a JSON document naming a mesh, its constraints and solver settings. `arap deform --scene` reads
/// it; the viewer saves and loads it.
///
/// Format (every key is optional, except that each handle needs "vertices" or "group"; keys are case-sensitive):
/// ```json
/// { "mesh": "bar2.off",
///   "selection": "bar2-selection.dmat",
///   "fixed": [0, 1, 2],
///   "handles": [ { "vertices": [330, 331, 332], "translate": [75, -90, 0],
///                  "rotate": { "axis": [0, 0, 1], "degrees": 30, "center": [15, 150, -15] } },
///                { "group": 1, "matrix": [[2, 0, 0], [0, 1, 0], [0, 0, 1]], "center": [0, 0, 0] } ],
///   "solver": { "max_iterations": 1000, "tolerance": 1e-4, "acceleration": "lbfgs",
///               "energy": "spokes-and-rims", "weights": "cotangent", "backend": "cholesky" } }
/// ```
/// Rules:
/// - "mesh": a non-empty string; a relative path is resolved against the scene file's folder. The CLI uses it only
///   when no mesh is given on the command line.
/// - "fixed": vertex ids (non-negative JSON integers, or a selector, below) that keep their rest positions; empty when
///   absent.
/// - "fixed_positions": optional, one point [x, y, z] per "fixed" vertex, in the same order: where those vertices are
///   held instead of their rest positions (the viewer writes it for vertices pinned after a deformation). It cannot
///   be combined with "selection". An id
///   listed twice in one list ("fixed" or a handle's "vertices") is refused by readScene.
/// - "handles": an array of handle objects (empty when absent). Each has exactly one of
///   - "vertices": a non-empty array of vertex ids (or a selector, below), or
///   - "group": a group number k >= 0 of the scene's "selection" (see below),
///   optionally "start_positions": one point [x, y, z] per vertex of the handle, in the order of "vertices" (or of
///   ascending id for "group"): where the motion starts from instead of the rest positions (the viewer writes it for
///   a handle grabbed after a deformation);
///   and a motion x -> L·(x − c) + c + t where
///   - "translate": t, three finite numbers (default 0);
///   - "rotate": { "axis": three finite numbers, not all zero (need not be unit length), "degrees": a finite number
///     (counter-clockwise about the axis), "center": c, three finite numbers (optional) }, giving
///     L = HandleMotion::rotationAboutAxis(axis, degrees); or
///   - "matrix": L written as three rows of three finite numbers, for a linear part that is not a rotation (such as
///     a deformation-survey `.def` motion); "rotate" and "matrix" exclude each other. With "matrix", the centre is the
///     handle-level key "center" (optional); "center" is refused at the handle level without "matrix".
///   L is the identity when neither is given. When c is absent the centre is the centroid of the start positions.
/// - "selection": the path (relative to the scene file's folder) of a libigl ASCII `.dmat` vector with one entry per
///   mesh vertex: −1 free, k >= 0 handle group k (readDmatSelection). With a selection:
///   - a handle {"group": k} moves every vertex whose entry is k (in ascending id order); k must occur in the
///     selection, and at most one handle may name a given group;
///   - every group of the selection that no handle names becomes stable, as libigl's tutorial 405 constrains every
///     vertex with S >= 0: its vertices are appended to "fixed" (ascending group, then ascending id; ids already in
///     "fixed" are not repeated);
///   - "fixed" and "vertices" lists may still be given; a vertex in two of the resulting lists (stable and a
///     handle, or two handles) is refused by Scene::validate().
///   A handle with "group" in a scene without "selection" is refused.
/// - "region": the region of interest, the only vertices that may move (every other vertex stays exactly where it
///   is, and the solve costs what the region costs): an array of distinct vertex ids, which must include every
///   "fixed" and handle vertex; or {"group": k}, the vertices of group k of the scene's "selection" together with
///   every constrained vertex (group k then is not made stable, and no handle may name it). Absent: every vertex.
/// - "baked": an array of earlier edits, oldest first, each an object with the keys "fixed", "fixed_positions",
///   "handles" and "region" as above (relative to the rest pose the edit before it left): each is solved and baked
///   into the rest pose in turn, and the scene's own constraints then apply to the last rest pose. The viewer writes
///   it when its shape was baked (B), so that the scene replays the chain of edits.
/// - "solver": an object whose keys are those of solverSettings() ("max_iterations" an integer >= 0, "tolerance" a
///   finite number >= 0, "acceleration", "energy", "weights" and "backend" one of their names as strings); each key
///   given overrides that setting.
/// - Vertex selectors: wherever a vertex list goes ("fixed", a handle's "vertices", "region", and the same keys in
///   each "baked" edit), a selector object or an array of them (their union) may stand instead of the ids:
///   {"box": ...}, {"sphere": ...}, {"plane": ...}, {"lowest": f}, {"highest": f}, {"rings": k, "around": p},
///   {"file": "feet.txt"} (see arap/vertex_selector.h; a file is found relative to the scene file's folder). They
///   are resolved against the input mesh's rest positions once the mesh is known (Scene::resolveSelectors), inside
///   "baked" too, and cannot be combined with "fixed_positions" or a handle's "start_positions", which need ids.
/// - Any other key, anywhere, is refused with a message naming the key, where it is and the keys expected there;
///   so is a key written twice in one object.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "arap/constraints.h"
#include "arap/mesh.h"
#include "arap/solver_options.h"
#include "arap/vertex_selector.h"

namespace arap {

/// Solver settings given by a scene: the values of some settings of solverSettings(), by key.
struct SolverOverrides {
  std::vector<std::pair<std::string, std::string>> values;  ///< (key, value as text), in table order, each checked.

  /// Every setting of `options` (what the viewer saves).
  static SolverOverrides allOf(const SolverOptions& options);
  /// The value given for `key`, or nullopt.
  std::optional<std::string> value(std::string_view key) const;
  /// Sets every given setting in `options`.
  void applyTo(SolverOptions& options) const;
};

/// A scene key whose vertices a selector chooses, kept by readScene until the mesh is known.
struct SceneSelector {
  /// The vertex list the selector fills.
  enum class Target {
    Fixed,   ///< Constraints::stable (before the stable groups of a selection, which stay appended).
    Handle,  ///< Constraints::handles[handle].vertices.
    Region,  ///< Constraints::region.
  };
  std::string file;  ///< The scene file, as messages name it.
  std::string key;   ///< Its JSON path: "fixed", "handles[0].vertices", "baked[1].region".
  int stage = -1;    ///< -1 for the scene's own constraints, i for baked[i].
  Target target = Target::Fixed;  ///< The list it fills.
  std::size_t handle = 0;  ///< The handle's index, for Target::Handle.
  /// For Fixed and Handle: the stage's region is a selection group ({"group": k}), which takes in every constrained
  /// vertex, so the chosen vertices join it too.
  bool joinsRegion = false;
  VertexSelector selector;  ///< What the key chooses.
};

/// The contents of a scene file, with paths resolved and selection groups expanded.
struct Scene {
  std::optional<std::filesystem::path> mesh;  ///< Resolved against the scene file's folder; unset when not given.
  Constraints constraints;                    ///< Groups from a selection already expanded into vertex lists.
  /// Earlier edits, oldest first: each is solved from the shape the previous one left and then baked (made the rest
  /// pose, ArapSolver::bake) before `constraints` apply (bakeStages). Empty for most scenes.
  std::vector<Constraints> baked;
  SolverOverrides solver;                     ///< Settings the scene overrides.
  std::optional<int> selectionLength;         ///< Entries of the .dmat, when one was used (must equal #V).
  /// The keys chosen by selectors, not resolved yet: their lists in `constraints` and `baked` are empty (or hold
  /// only a selection's stable groups) until resolveSelectors fills them. Empty for a scene of ids only.
  std::vector<SceneSelector> selectors;

  /// Resolves every selector against the input mesh's rest positions `positions` (#V by 3) and `triangles` (#F by
  /// 3), in file order, fills the lists they stand for (ascending ids) and empties `selectors`. Returns one line per
  /// selector for a person, `fixed: the lowest 10% along y chose 412 vertices.` (none for a scene of ids). Throws
  /// InputError naming the scene file and the key when a selector chooses no vertex or a file's id is out of range
  /// (VertexSelector::resolve); the scene is then unchanged. Call it before validate. Cost O(#V) per selector.
  std::vector<std::string> resolveSelectors(const Positions& positions, const Triangles& triangles);

  /// Throws InputError naming `scenePath` when the scene does not fit a mesh of `vertexCount` vertices: selectors
  /// not yet resolved (resolveSelectors), a selection
  /// whose length is not `vertexCount`, or constraints refused by Constraints::validate (ids out of range, a vertex
  /// constrained twice, an empty group, a non-finite motion). Cost O(#constrained vertices).
  void validate(int vertexCount, const std::filesystem::path& scenePath) const;
};

/// Reads and checks a scene file (the format above): JSON syntax, types, finite numbers, non-zero rotation axes,
/// non-negative integer ids and groups, solver settings as solverSettings() takes them, no unknown or repeated keys, no id twice in one list; reads the "selection" file, if any, and
/// expands its groups; parses vertex selectors (reading their id files) and keeps them in Scene::selectors, since
/// resolving them needs the mesh. Ids are not checked against a mesh here (see Scene::validate). Throws InputError
/// naming the file and the JSON path of the problem
/// (`bar.json: handles[1].rotate: unknown key "angle"; expected axis, degrees, center.`), or the line and column for
/// malformed JSON; problems in the selection file are reported with that file's name and line, after the scene's.
/// Not on the interactive path: O(file size + #selection entries).
Scene readScene(const std::filesystem::path& path);

/// Writes `scene` to `path` atomically (writeFileAtomically), in the format above, so that readScene gives back the
/// same constraints (to 1e-12) and solver overrides:
/// - "mesh" is written relative to the scene file's folder when the two share a folder below the root (/work/a.json
///   and /work/meshes/bar.off give "meshes/bar.off"), absolute otherwise;
/// - vertices chosen by selectors are written as the ids they resolved to; stable vertices are written as
///   "fixed", each handle as "vertices", the region, when set, as an id list, and
///   "baked" (each stage the same way) when there are earlier edits (a
///   selection is not written back, so `selectionLength` is dropped and the written scene does not depend on the
///   .dmat file);
/// - a handle's linear part is written as "rotate" (axis + degrees from Eigen::AngleAxisd, in the fewest digits,
///   from 6 up, that still rebuild it; "center" when set) when rotationAboutAxis() rebuilds it to 1e-12, as "matrix"
///   (with a handle-level "center" when set) otherwise, and not at all when it is exactly the identity and no centre
///   is set; "translate" is written when it is not zero.
/// Throws OutputError when the scene has selectors not yet resolved (the file would lose those vertices), when the
/// file cannot be written (see writeFileAtomically) or a number is not finite (JSON cannot hold it).
void writeScene(const std::filesystem::path& path, const Scene& scene);

}  // namespace arap
