// Selections, handle groups, their motions and the undo history.

#include "interaction_state.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace arap::viewer {

namespace {
constexpr double kDefaultStepFraction = 0.01;  // Of the bounding-box diagonal.
constexpr double kLargeRotationFactor = 3.0;   // Shift+Q/E: 15° from the default 5°.
// × diagonal: a vertex pinned this close to its rest position is pinned at rest. The solver reproduces an
// undeformed shape only up to round-off (~1e-16 relative); snapping keeps a scene saved from an undeformed session
// free of "fixed_positions", and is far below anything that can be seen or picked.
constexpr double kRestSnapFraction = 1e-9;

bool isIdentityMotion(const HandleMotion& motion) {
  return motion.linear.isIdentity(0.0) && motion.translation.isZero(0.0);
}

// Sorts a group's vertices by id, keeping each one's start position with it.
void sortGroup(HandleGroup& group) {
  std::vector<std::pair<int, Eigen::Vector3d>> entries;
  entries.reserve(group.vertices.size());
  for (size_t k = 0; k < group.vertices.size(); ++k) entries.emplace_back(group.vertices[k], group.startPositions[k]);
  std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t k = 0; k < entries.size(); ++k) std::tie(group.vertices[k], group.startPositions[k]) = entries[k];
}

std::vector<char> maskOf(const std::vector<int>& vertices, Eigen::Index vertexCount) {
  std::vector<char> mask(static_cast<size_t>(vertexCount), 0);
  for (const int v : vertices) {
    if (v >= 0 && v < vertexCount) mask[v] = 1;
  }
  return mask;
}

// The vertices `mask` marks, sorted.
std::vector<int> listOf(const std::vector<char>& mask) {
  std::vector<int> vertices;
  for (size_t v = 0; v < mask.size(); ++v) {
    if (mask[v]) vertices.push_back(static_cast<int>(v));
  }
  return vertices;
}
}  // namespace

InteractionState::InteractionState(Positions rest) : original_(rest), rest_(std::move(rest)) {
  diagonal_ = boundingBoxDiagonal(rest_.value());
  translationStep_ = diagonal_ > 0 ? kDefaultStepFraction * diagonal_ : kDefaultStepFraction;
}

InteractionState::Snapshot InteractionState::snapshot() const {
  return {pins_, groups_, current_, region(), bakedCount_};
}

void InteractionState::restore(Snapshot snapshot) {
  pins_ = std::move(snapshot.pins);
  groups_ = std::move(snapshot.groups);
  current_ = snapshot.current;
  if (snapshot.region != region()) region_.set(std::move(snapshot.region));
  if (snapshot.bakedCount != bakedCount_) {
    bakedCount_ = snapshot.bakedCount;
    rest_.set(bakedCount_ == 0 ? original_ : baked_[bakedCount_ - 1].rest);
  }
  changed();
}

void InteractionState::record() {
  if (dragging_) return;  // A drag is recorded once, when it starts.
  undo_.push_back(snapshot());
  if (undo_.size() > kHistoryLimit) undo_.erase(undo_.begin());
  redo_.clear();
}

void InteractionState::removeFromAll(const std::vector<char>& mask) {
  const auto masked = [&](int v) { return mask[v] != 0; };
  pins_.erase(std::remove_if(pins_.begin(), pins_.end(), [&](const Pin& pin) { return masked(pin.vertex); }),
              pins_.end());
  for (auto& group : groups_) {
    size_t kept = 0;
    for (size_t k = 0; k < group.vertices.size(); ++k) {
      if (masked(group.vertices[k])) continue;
      group.vertices[kept] = group.vertices[k];
      group.startPositions[kept] = group.startPositions[k];
      ++kept;
    }
    group.vertices.resize(kept);
    group.startPositions.resize(kept);
  }
}

void InteractionState::requireShapeOf(const Positions& current, const char* caller) const {
  if (current.rows() != rest().rows() || current.cols() != 3) {
    throw std::invalid_argument(std::string("InteractionState::") + caller + ": the current positions are " +
                                std::to_string(current.rows()) + " by " + std::to_string(current.cols()) +
                                ", expected " + std::to_string(rest().rows()) + " by 3.");
  }
}

Eigen::Vector3d InteractionState::heldAt(int vertex, const Positions& current) const {
  const Eigen::Vector3d restPosition = rest().row(vertex).transpose();
  const Eigen::Vector3d now = current.row(vertex).transpose();
  return (now - restPosition).norm() <= kRestSnapFraction * diagonal_ ? restPosition : now;
}

void InteractionState::addStable(const std::vector<int>& vertices, const Positions& current) {
  requireShapeOf(current, "addStable");
  if (vertices.empty()) return;
  record();
  auto mask = maskOf(vertices, rest().rows());
  for (const Pin& pin : pins_) mask[pin.vertex] = 0;  // Already stable: keeps where it is held.
  removeFromAll(mask);
  // Merge the new vertices into the sorted stable list, each held where it is on screen now.
  std::vector<Pin> pins;
  pins.reserve(pins_.size() + vertices.size());
  size_t k = 0;
  for (Eigen::Index v = 0; v < rest().rows(); ++v) {
    if (k < pins_.size() && pins_[k].vertex == v) {
      pins.push_back(pins_[k++]);
    } else if (mask[v]) {
      pins.push_back({static_cast<int>(v), heldAt(static_cast<int>(v), current)});
    }
  }
  pins_ = std::move(pins);
  changed();
}

void InteractionState::addHandles(const std::vector<int>& vertices, const Positions& current) {
  requireShapeOf(current, "addHandles");
  if (vertices.empty()) return;
  record();
  const auto mask = maskOf(vertices, rest().rows());
  const bool moved = current_ >= 0 && !groups_[current_].vertices.empty() &&
                     !isIdentityMotion(groups_[current_].motion);
  if (current_ < 0 || moved) {
    groups_.push_back({});
    current_ = static_cast<int>(groups_.size()) - 1;
  }
  removeFromAll(mask);
  HandleGroup& group = groups_[current_];
  for (Eigen::Index v = 0; v < rest().rows(); ++v) {
    if (!mask[v]) continue;
    group.vertices.push_back(static_cast<int>(v));
    group.startPositions.push_back(heldAt(static_cast<int>(v), current));
  }
  sortGroup(group);
  changed();
}

void InteractionState::removeVertices(const std::vector<int>& vertices) {
  if (vertices.empty()) return;
  record();
  removeFromAll(maskOf(vertices, rest().rows()));
  changed();
}

void InteractionState::newGroup() {
  if (current_ >= 0 && groups_[current_].vertices.empty()) return;
  record();
  groups_.push_back({});
  current_ = static_cast<int>(groups_.size()) - 1;
  changed();
}

void InteractionState::nextGroup() {
  if (groups_.empty()) return;
  current_ = (current_ + 1) % static_cast<int>(groups_.size());
  changed();
}

void InteractionState::clear() {
  if (pins_.empty() && groups_.empty() && !region()) return;
  record();
  pins_.clear();
  groups_.clear();
  current_ = -1;
  if (region()) region_.set(std::nullopt);
  changed();
}

void InteractionState::paintRegion(const std::vector<int>& vertices) {
  std::vector<char> inside = maskOf(region() ? *region() : std::vector<int>{}, rest().rows());
  for (const int v : vertices) inside[v] = 1;
  setRegion(listOf(inside));
}

void InteractionState::eraseRegion(const std::vector<int>& vertices) {
  std::vector<char> inside = region() ? maskOf(*region(), rest().rows()) : std::vector<char>(rest().rows(), 1);
  for (const int v : vertices) inside[v] = 0;
  setRegion(listOf(inside));
}

bool InteractionState::setRegion(std::optional<std::vector<int>> region) {
  if (region == region_.value()) return false;
  record();
  region_.set(std::move(region));
  changed();
  return true;
}

void InteractionState::load(const Constraints& constraints, std::vector<BakedEdit> baked) {
  baked_ = std::move(baked);
  bakedCount_ = baked_.size();
  rest_.set(bakedCount_ == 0 ? original_ : baked_.back().rest);
  // Sort the stable vertices together with their positions; a repeated vertex keeps its first position.
  pins_.clear();
  pins_.reserve(constraints.stable.size());
  for (size_t k = 0; k < constraints.stable.size(); ++k) {
    const int v = constraints.stable[k];
    pins_.push_back({v, constraints.stablePositions.empty() ? Eigen::Vector3d(rest().row(v).transpose())
                                                            : constraints.stablePositions[k]});
  }
  const auto byVertex = [](const Pin& a, const Pin& b) { return a.vertex < b.vertex; };
  const auto sameVertex = [](const Pin& a, const Pin& b) { return a.vertex == b.vertex; };
  std::stable_sort(pins_.begin(), pins_.end(), byVertex);
  pins_.erase(std::unique(pins_.begin(), pins_.end(), sameVertex), pins_.end());
  groups_ = constraints.handles;
  for (auto& group : groups_) {
    if (group.startPositions.empty()) {
      for (const int v : group.vertices) group.startPositions.push_back(rest().row(v).transpose());
    }
    sortGroup(group);
  }
  current_ = groups_.empty() ? -1 : 0;
  std::optional<std::vector<int>> region = constraints.region;
  if (region) {
    std::sort(region->begin(), region->end());
    region->erase(std::unique(region->begin(), region->end()), region->end());
  }
  region_.set(std::move(region));
  undo_.clear();
  redo_.clear();
  changed();
}

void InteractionState::bake(const Positions& shape) {
  requireShapeOf(shape, "bake");
  record();
  baked_.resize(bakedCount_);  // A bake after an undo replaces the bakes undone.
  baked_.push_back({constraints(), shape});
  bakedCount_ = baked_.size();
  rest_.set(shape);
  // Everything starts from the new rest pose, unmoved; a centre set for the old pose goes too.
  holdAllAtRest();
  for (auto& group : groups_) group.motion.center.reset();
  changed();
}

void InteractionState::holdAllAtRest() {
  for (Pin& pin : pins_) pin.position = rest().row(pin.vertex).transpose();
  for (auto& group : groups_) {
    group.motion.linear.setIdentity();
    group.motion.translation.setZero();
    for (size_t k = 0; k < group.vertices.size(); ++k) group.startPositions[k] = rest().row(group.vertices[k]).transpose();
  }
}

std::vector<Constraints> InteractionState::bakedConstraints() const {
  std::vector<Constraints> stages;
  for (size_t k = 0; k < bakedCount_; ++k) stages.push_back(baked_[k].constraints);
  return stages;
}

bool InteractionState::resetPose() {
  bool atRest = true;
  for (size_t k = 0; k < pins_.size() && atRest; ++k) {
    atRest = pins_[k].position == Eigen::Vector3d(rest().row(pins_[k].vertex).transpose());
  }
  for (const auto& group : groups_) atRest = atRest && isIdentityMotion(group.motion) && startsAtRest(group);
  if (atRest) return false;
  record();
  // The centres are kept: with the identity they do not move anything, and later rotations stay about them.
  holdAllAtRest();
  changed();
  return true;
}

bool InteractionState::startsAtRest(const HandleGroup& group) const {
  for (size_t k = 0; k < group.vertices.size(); ++k) {
    if (group.startPositions[k] != Eigen::Vector3d(rest().row(group.vertices[k]).transpose())) return false;
  }
  return true;
}

Eigen::Vector3d InteractionState::centerOf(const HandleGroup& group) const {
  return group.motion.center.value_or(startCentroid(group, rest()));
}

Eigen::Vector3d InteractionState::currentCentroid(int group) const {
  const HandleGroup& g = groups_.at(static_cast<size_t>(group));
  if (g.vertices.empty()) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d c = centerOf(g);
  return g.motion.linear * (startCentroid(g, rest()) - c) + c + g.motion.translation;
}

Eigen::Vector3d InteractionState::displacement(int group) const {
  const HandleGroup& g = groups_.at(static_cast<size_t>(group));
  return g.vertices.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(currentCentroid(group) - startCentroid(g, rest()));
}

bool InteractionState::translateCurrentGroup(const Eigen::Vector3d& delta) {
  if (current_ < 0 || groups_[current_].vertices.empty()) return false;
  record();
  groups_[current_].motion.translation += delta;
  changed();
  return true;
}

bool InteractionState::rotateCurrentGroup(const Eigen::Vector3d& axis, double degrees) {
  if (current_ < 0 || groups_[current_].vertices.empty()) return false;
  const Eigen::Vector3d pivot = currentCentroid(current_);
  record();
  HandleMotion& motion = groups_[current_].motion;
  const Eigen::Vector3d c = centerOf(groups_[current_]);
  // Composing R about the pivot p with x -> L(x - c) + c + t gives x -> RL(x - c) + R(c + t - p) + p, so the
  // centre stays c and only L and t change.
  const Eigen::Matrix3d rotation = HandleMotion::rotationAboutAxis(axis, degrees);
  motion.translation = rotation * (c + motion.translation - pivot) + pivot - c;
  motion.linear = rotation * motion.linear;
  changed();
  return true;
}

bool InteractionState::applyStep(StepKey key, const ScreenFrame& frame, bool large) {
  const double angle = rotationStepDegrees_ * (large ? kLargeRotationFactor : 1.0);
  switch (key) {
    case StepKey::Up: return translateCurrentGroup(translationStep_ * frame.up);
    case StepKey::Down: return translateCurrentGroup(-translationStep_ * frame.up);
    case StepKey::Left: return translateCurrentGroup(-translationStep_ * frame.right);
    case StepKey::Right: return translateCurrentGroup(translationStep_ * frame.right);
    case StepKey::RotateCcw: return rotateCurrentGroup(frame.towardsViewer, angle);
    case StepKey::RotateCw: return rotateCurrentGroup(frame.towardsViewer, -angle);
  }
  return false;
}

void InteractionState::beginDrag(int group) {
  if (group < 0 || group >= static_cast<int>(groups_.size())) return;
  record();
  current_ = group;
  dragging_ = true;
  changed();
}

void InteractionState::endDrag() { dragging_ = false; }

bool InteractionState::undo() {
  if (undo_.empty()) return false;
  redo_.push_back(snapshot());
  restore(std::move(undo_.back()));
  undo_.pop_back();
  return true;
}

bool InteractionState::redo() {
  if (redo_.empty()) return false;
  undo_.push_back(snapshot());
  restore(std::move(redo_.back()));
  redo_.pop_back();
  return true;
}

Constraints InteractionState::constraints() const {
  Constraints constraints;
  constraints.stable = stable();
  for (const Pin& pin : pins_) {
    if (pin.position != Eigen::Vector3d(rest().row(pin.vertex).transpose())) {
      constraints.stablePositions = stablePositions();
      break;
    }
  }
  for (const auto& group : groups_) {
    if (group.vertices.empty()) continue;
    constraints.handles.push_back(group);
    if (startsAtRest(group)) constraints.handles.back().startPositions.clear();
  }
  if (const auto& painted = region()) {
    std::vector<int> region = constraints.constrainedVertices();
    std::vector<int> merged;
    merged.reserve(region.size() + painted->size());
    std::set_union(painted->begin(), painted->end(), region.begin(), region.end(), std::back_inserter(merged));
    constraints.region = std::move(merged);
  }
  return constraints;
}

std::vector<int> InteractionState::stable() const {
  std::vector<int> vertices;
  vertices.reserve(pins_.size());
  for (const Pin& pin : pins_) vertices.push_back(pin.vertex);
  return vertices;
}

std::vector<Eigen::Vector3d> InteractionState::stablePositions() const {
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(pins_.size());
  for (const Pin& pin : pins_) positions.push_back(pin.position);
  return positions;
}

std::vector<int> InteractionState::handleVertices() const {
  std::vector<int> vertices;
  for (const auto& group : groups_) vertices.insert(vertices.end(), group.vertices.begin(), group.vertices.end());
  std::sort(vertices.begin(), vertices.end());
  return vertices;
}

int InteractionState::groupOf(int vertex) const {
  for (size_t g = 0; g < groups_.size(); ++g) {
    if (std::binary_search(groups_[g].vertices.begin(), groups_[g].vertices.end(), vertex)) return static_cast<int>(g);
  }
  return -1;
}

void InteractionState::setTranslationStep(double step) {
  if (step > 0) translationStep_ = step;
}

void InteractionState::setRotationStepDegrees(double degrees) {
  if (degrees > 0) rotationStepDegrees_ = degrees;
}

}  // namespace arap::viewer
