// Selections, handle groups, their motions and the undo history.

#include "interaction_state.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace arap::viewer {

namespace {
constexpr double kDefaultStepFraction = 0.01;  // Of the bounding-box diagonal.
constexpr double kLargeRotationFactor = 3.0;   // Shift+Q/E: 15° from the default 5°.

bool isIdentityMotion(const HandleMotion& motion) {
  return motion.linear.isIdentity(0.0) && motion.translation.isZero(0.0);
}

std::vector<char> maskOf(const std::vector<int>& vertices, Eigen::Index vertexCount) {
  std::vector<char> mask(static_cast<size_t>(vertexCount), 0);
  for (const int v : vertices) {
    if (v >= 0 && v < vertexCount) mask[v] = 1;
  }
  return mask;
}
}  // namespace

InteractionState::InteractionState(Positions rest) : rest_(std::move(rest)) {
  const double diagonal = boundingBoxDiagonal(rest_);
  translationStep_ = diagonal > 0 ? kDefaultStepFraction * diagonal : kDefaultStepFraction;
}

InteractionState::Snapshot InteractionState::snapshot() const { return {stable_, groups_, current_}; }

void InteractionState::restore(Snapshot snapshot) {
  stable_ = std::move(snapshot.stable);
  groups_ = std::move(snapshot.groups);
  current_ = snapshot.current;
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
  stable_.erase(std::remove_if(stable_.begin(), stable_.end(), masked), stable_.end());
  for (auto& group : groups_) {
    group.vertices.erase(std::remove_if(group.vertices.begin(), group.vertices.end(), masked), group.vertices.end());
  }
}

void InteractionState::addStable(const std::vector<int>& vertices) {
  if (vertices.empty()) return;
  record();
  const auto mask = maskOf(vertices, rest_.rows());
  removeFromAll(mask);
  for (Eigen::Index v = 0; v < rest_.rows(); ++v) {
    if (mask[v]) stable_.push_back(static_cast<int>(v));
  }
  std::sort(stable_.begin(), stable_.end());
  changed();
}

void InteractionState::addHandles(const std::vector<int>& vertices) {
  if (vertices.empty()) return;
  record();
  const auto mask = maskOf(vertices, rest_.rows());
  const bool moved = current_ >= 0 && !groups_[current_].vertices.empty() &&
                     !isIdentityMotion(groups_[current_].motion);
  if (current_ < 0 || moved) {
    groups_.push_back({});
    current_ = static_cast<int>(groups_.size()) - 1;
  }
  removeFromAll(mask);
  auto& group = groups_[current_].vertices;
  for (Eigen::Index v = 0; v < rest_.rows(); ++v) {
    if (mask[v]) group.push_back(static_cast<int>(v));
  }
  std::sort(group.begin(), group.end());
  changed();
}

void InteractionState::removeVertices(const std::vector<int>& vertices) {
  if (vertices.empty()) return;
  record();
  removeFromAll(maskOf(vertices, rest_.rows()));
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
  if (stable_.empty() && groups_.empty()) return;
  record();
  stable_.clear();
  groups_.clear();
  current_ = -1;
  changed();
}

void InteractionState::load(const Constraints& constraints) {
  stable_ = constraints.stable;
  std::sort(stable_.begin(), stable_.end());
  groups_ = constraints.handles;
  for (auto& group : groups_) std::sort(group.vertices.begin(), group.vertices.end());
  current_ = groups_.empty() ? -1 : 0;
  undo_.clear();
  redo_.clear();
  changed();
}

Eigen::Vector3d InteractionState::centerOf(const HandleGroup& group) const {
  return group.motion.center.value_or(restCentroid(group, rest_));
}

Eigen::Vector3d InteractionState::currentCentroid(int group) const {
  const HandleGroup& g = groups_.at(static_cast<size_t>(group));
  if (g.vertices.empty()) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d c = centerOf(g);
  const Eigen::Vector3d restCenter = restCentroid(g, rest_);
  return g.motion.linear * (restCenter - c) + c + g.motion.translation;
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
  constraints.stable = stable_;
  for (const auto& group : groups_) {
    if (!group.vertices.empty()) constraints.handles.push_back(group);
  }
  return constraints;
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
