#pragma once
/// What the user has selected and how the handles have been moved: the mode, the stable vertices and where each is
/// held, the handle groups and their motions, the undo history and the key-step logic. GL-free so it is unit-tested;
/// the viewer turns events into calls on it and sends constraints() to the solver whenever revision() changes.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "arap/constraints.h"
#include "arap/mesh.h"
#include "revision.h"

namespace arap::viewer {

/// What a left click does.
enum class Mode {
  Camera,  ///< Clicks orbit the camera.
  Pin,     ///< Clicks add stable vertices.
  Grab,    ///< Clicks add handle vertices to the current group; dragging a handle vertex moves its group.
  Region,  ///< Clicks paint the region of interest (Ctrl: erase from it).
};

/// A fixed-size move of the current handle group, bound to a key.
enum class StepKey {
  Up,         ///< W: by one step along the view's up direction.
  Left,       ///< A: along −right.
  Down,       ///< S: along −up.
  Right,      ///< D: along right.
  RotateCcw,  ///< Q: counter-clockwise on screen about the group's current centroid.
  RotateCw,   ///< E: clockwise.
};

/// The camera frame a step is taken in: unit vectors in mesh coordinates.
struct ScreenFrame {
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();     ///< Screen right.
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();        ///< Screen up.
  Eigen::Vector3d towardsViewer = Eigen::Vector3d::UnitZ();  ///< Out of the screen (the rotation axis).
};

/// An edit baked into the rest pose: its constraints (relative to the rest pose before it) and the pose it left.
struct BakedEdit {
  Constraints constraints;  ///< What was pinned, moved and the region when it was baked.
  Positions rest;           ///< The shape then (#V by 3): the rest pose from this edit on.
};

/// The editable constraint state of a viewer session.
class InteractionState {
 public:
  /// `rest` is the #V by 3 rest pose: it gives the groups' rest centroids and the default translation step
  /// (1% of its bounding-box diagonal).
  explicit InteractionState(Positions rest);

  /// What a left click does now (default: camera).
  Mode mode() const { return mode_; }
  void setMode(Mode mode) { mode_ = mode; }

  /// Makes `vertices` stable (taking them out of any handle group), each held where `current` (#V by 3, the shape on
  /// screen) has it now, so pinning after a deformation pins in place; a vertex that is already stable keeps its
  /// position. A position within round-off of the rest position is taken as the rest position. Recorded for undo.
  /// Throws std::invalid_argument when `current` does not have #V rows. Cost: O(#V).
  void addStable(const std::vector<int>& vertices, const Positions& current);
  /// Adds `vertices` to the current handle group (taking them out of the stable set and of other groups), each
  /// starting where `current` (#V by 3, the shape on screen) has it, so nothing moves when it is added (snapped to
  /// the rest position within round-off, as addStable). When the current group has already been moved, a new group
  /// is started first so the new vertices do not jump. Recorded for undo. Throws std::invalid_argument when
  /// `current` does not have #V rows. Cost: O(#V).
  void addHandles(const std::vector<int>& vertices, const Positions& current);
  /// Removes `vertices` from every constraint. Recorded for undo.
  void removeVertices(const std::vector<int>& vertices);
  /// Starts a new, empty handle group and makes it current (does nothing when the current group is still empty).
  void newGroup();
  /// Makes the next group current, wrapping around.
  void nextGroup();
  /// Removes every constraint and the region. Recorded for undo.
  void clear();

  /// Adds `vertices` to the region of interest (which starts empty when there is none). Recorded for undo.
  void paintRegion(const std::vector<int>& vertices);
  /// Takes `vertices` out of the region (out of the whole mesh when there is no region). Recorded for undo.
  void eraseRegion(const std::vector<int>& vertices);
  /// Replaces the region: sorted, each once; nullopt = none (every vertex may move). Recorded for undo when it
  /// changes; returns whether it did.
  bool setRegion(std::optional<std::vector<int>> region);
  /// The region as painted, sorted (nullopt = none); constraints() adds the pinned and grabbed vertices to it.
  const std::optional<std::vector<int>>& region() const { return region_.value(); }
  /// Increases whenever the region changes (also by undo, redo and load), so the viewer redraws its dimming.
  Revision regionRevision() const { return region_.revision(); }
  /// Replaces the whole state with `constraints` (e.g. loaded from a scene, with its stablePositions and region
  /// when given) on the rest pose the `baked` edits left (the scene's "baked" stages, replayed); clears the history.
  void load(const Constraints& constraints, std::vector<BakedEdit> baked = {});

  /// Bakes `shape` (#V by 3, the shape on screen): it becomes the rest pose, and every pin and handle starts from
  /// it unmoved (selections, groups and region kept). Recorded for undo: undoing it brings back the previous rest
  /// pose and constraints. Throws std::invalid_argument when `shape` does not have #V rows.
  void bake(const Positions& shape);
  /// The current rest pose: the mesh's, or the shape of the latest bake in effect.
  const Positions& rest() const { return rest_.value(); }
  /// The constraints of the bakes in effect, oldest first (the scene's "baked").
  std::vector<Constraints> bakedConstraints() const;
  /// How many bakes are in effect.
  std::size_t bakedCount() const { return bakedCount_; }
  /// Increases whenever rest() changes (bake, undo or redo across one, load), so the viewer tells the solver.
  Revision restRevision() const { return rest_.revision(); }
  /// Returns to the rest pose without losing any selection: every group's motion becomes the identity from its
  /// vertices' rest positions and every stable vertex is held at its rest position; the stable set, the groups and the current group stay. Recorded
  /// for undo; returns false (and records nothing) when the state is already at rest.
  bool resetPose();

  /// Moves the current group by one step; returns false when there is no non-empty current group. `large` is
  /// Shift (a 3× larger rotation). Recorded for undo.
  bool applyStep(StepKey key, const ScreenFrame& frame, bool large = false);
  /// Translates the current group by `delta` (mesh units). Recorded for undo unless inside a drag.
  bool translateCurrentGroup(const Eigen::Vector3d& delta);
  /// Rotates the current group by `degrees` counter-clockwise about `axis` through its current centroid.
  bool rotateCurrentGroup(const Eigen::Vector3d& axis, double degrees);

  /// Starts dragging group `group` (made current); the whole drag is one undo step.
  void beginDrag(int group);
  /// Ends the drag started by beginDrag().
  void endDrag();
  /// True between beginDrag() and endDrag().
  bool dragging() const { return dragging_; }

  /// Undoes or redoes the latest change of selections or motions; returns false when there is nothing to do.
  bool undo();
  bool redo();
  /// True when undo() or redo() would change something.
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }

  /// The constraints for the solver (empty groups left out, stable vertices sorted). stablePositions (a group's
  /// startPositions) is left empty when every stable vertex is held at (every vertex of the group starts from) its
  /// rest position, so a scene saved from a fresh session stays minimal. The region, when there is one, includes
  /// every pinned and grabbed vertex: pinning or grabbing outside it widens it.
  Constraints constraints() const;
  /// Increases on every change (never to a revision another state had), so a caller can tell when to resend
  /// constraints().
  Revision revision() const { return revision_; }

  /// The stable vertices, sorted. Cost: O(#stable), a copy.
  std::vector<int> stable() const;
  /// Where each stable vertex is held (mesh coordinates), aligned with stable(). Cost: O(#stable), a copy.
  std::vector<Eigen::Vector3d> stablePositions() const;
  /// All groups, including an empty current one; each with its startPositions filled in.
  const std::vector<HandleGroup>& groups() const { return groups_; }
  /// Index into groups() of the current group (-1 when there is none).
  int currentGroup() const { return current_; }
  /// Every handle vertex of every group, sorted.
  std::vector<int> handleVertices() const;
  /// The group a vertex belongs to, or -1. Cost: O(total handle vertices).
  int groupOf(int vertex) const;
  /// Where a group's start centroid is now (the centre its next rotation turns about).
  Eigen::Vector3d currentCentroid(int group) const;
  /// How far a group's start centroid has moved (currentCentroid minus where it started).
  Eigen::Vector3d displacement(int group) const;

  /// Translation step in mesh units (default 1% of the bounding-box diagonal); `+`/`-` double and halve it.
  double translationStep() const { return translationStep_; }
  void setTranslationStep(double step);
  /// Rotation step in degrees (default 5; Shift gives 3× this, i.e. 15°).
  double rotationStepDegrees() const { return rotationStepDegrees_; }
  void setRotationStepDegrees(double degrees);

  /// The number of entries the undo history keeps.
  static constexpr std::size_t kHistoryLimit = 500;

 private:
  // A stable vertex and where it is held, kept together so that no edit can move one without the other.
  struct Pin {
    int vertex = -1;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  // Mesh coordinates.
  };
  struct Snapshot {
    std::vector<Pin> pins;
    std::vector<HandleGroup> groups;
    int current = -1;
    std::optional<std::vector<int>> region;
    std::size_t bakedCount = 0;
  };
  Snapshot snapshot() const;
  void restore(Snapshot snapshot);
  void record();  // Pushes the current state on the undo stack before a change and clears redo.
  void changed() { revision_ = freshRevision(); }
  void removeFromAll(const std::vector<char>& mask);
  Eigen::Vector3d centerOf(const HandleGroup& group) const;
  bool startsAtRest(const HandleGroup& group) const;
  // Every pin held at its rest position, every group starting there with no rotation or translation (centres kept).
  void holdAllAtRest();
  // Throws std::invalid_argument unless `current` is #V by 3.
  void requireShapeOf(const Positions& current, const char* caller) const;
  // Where a vertex is held or starts when selected on the shape `current`: there, or at rest within round-off.
  Eigen::Vector3d heldAt(int vertex, const Positions& current) const;

  Positions original_;            // The mesh's rest pose.
  std::vector<BakedEdit> baked_;  // Bakes, oldest first; the first bakedCount_ are in effect (redo keeps the rest).
  std::size_t bakedCount_ = 0;
  Versioned<Positions> rest_;  // original_, or baked_[bakedCount_ − 1].rest.
  double diagonal_ = 0;
  Mode mode_ = Mode::Camera;
  std::vector<Pin> pins_;  // The stable vertices, sorted by vertex.
  std::vector<HandleGroup> groups_;
  int current_ = -1;
  Versioned<std::optional<std::vector<int>>> region_;  // Sorted.
  bool dragging_ = false;
  std::vector<Snapshot> undo_;
  std::vector<Snapshot> redo_;
  Revision revision_ = freshRevision();
  double translationStep_ = 0;
  double rotationStepDegrees_ = 5.0;
};

}  // namespace arap::viewer
