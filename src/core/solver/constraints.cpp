#include "arap/constraints.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "arap/errors.h"

namespace arap {
namespace {

// Where a vertex was first listed, for messages: -1 = stable, k >= 0 = handle group k.
std::string describeOwner(int owner) {
  return owner < 0 ? std::string("the stable set") : "handle group " + std::to_string(owner);
}

void checkId(int id, int vertexCount, const std::string& source, const std::string& list) {
  if (id < 0 || id >= vertexCount) {
    throw InputError(source + ": " + list + " lists vertex " + std::to_string(id) + ", but the mesh has " +
                     std::to_string(vertexCount) + " vertices (valid ids are 0 to " + std::to_string(vertexCount - 1) +
                     ").");
  }
}

// `positions` is empty or gives one finite point per id of `ids`. Messages call the list `listName` ("the 2 stable
// vertices") and one of its points `pointName` followed by the id ("the position of stable vertex").
void checkPositions(const std::vector<Eigen::Vector3d>& positions, const std::vector<int>& ids,
                    const std::string& source, const std::string& listName, const std::string& pointName) {
  if (positions.empty()) return;
  if (positions.size() != ids.size()) {
    throw InputError(source + ": " + std::to_string(positions.size()) + " positions are given for the " +
                     std::to_string(ids.size()) + " " + listName + "; give one per vertex, or none.");
  }
  for (std::size_t k = 0; k < positions.size(); ++k) {
    if (!positions[k].allFinite()) {
      throw InputError(source + ": " + pointName + " " + std::to_string(ids[k]) + " has a number that is not finite.");
    }
  }
}

}  // namespace

Eigen::Matrix3d HandleMotion::rotationAboutAxis(const Eigen::Vector3d& axis, double degrees) {
  if (!axis.allFinite() || !std::isfinite(degrees)) {
    throw InputError("A rotation needs a finite axis and angle.");
  }
  const double length = axis.norm();
  if (!(length > 0)) throw InputError("A rotation axis must not be the zero vector.");
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis / length).toRotationMatrix();
}

bool Constraints::empty() const {
  return stable.empty() && std::all_of(handles.begin(), handles.end(),
                                       [](const HandleGroup& group) { return group.vertices.empty(); });
}

void Constraints::validate(int vertexCount, const std::string& source) const {
  // owner[id]: kUnlisted, kStable, or the handle group's number.
  constexpr int kUnlisted = -2, kStable = -1;
  std::vector<int> owner(static_cast<std::size_t>(std::max(vertexCount, 0)), kUnlisted);
  auto claim = [&](int id, int group, const std::string& list) {
    checkId(id, vertexCount, source, list);
    int& current = owner[static_cast<std::size_t>(id)];
    if (current != kUnlisted && current != group) {
      throw InputError(source + ": vertex " + std::to_string(id) + " is in both " + describeOwner(current) +
                       " and " + describeOwner(group) + "; a vertex can be constrained only once.");
    }
    current = group;
  };
  for (const int id : stable) claim(id, kStable, "the stable set");
  checkPositions(stablePositions, stable, source, "stable vertices", "the position of stable vertex");
  for (std::size_t k = 0; k < handles.size(); ++k) {
    const auto& group = handles[k];
    const std::string name = "handle group " + std::to_string(k);
    if (group.vertices.empty()) throw InputError(source + ": " + name + " has no vertices.");
    for (const int id : group.vertices) claim(id, static_cast<int>(k), name);
    checkPositions(group.startPositions, group.vertices, source, "vertices of " + name,
                   "the start position in " + name + " of vertex");
    const auto& motion = group.motion;
    if (!motion.linear.allFinite() || !motion.translation.allFinite() ||
        (motion.center && !motion.center->allFinite())) {
      throw InputError(source + ": the motion of " + name + " has a number that is not finite.");
    }
  }
  if (!region) return;
  std::vector<char> inRegion(owner.size(), 0);
  for (const int id : *region) {
    checkId(id, vertexCount, source, "the region");
    inRegion[static_cast<std::size_t>(id)] = 1;
  }
  auto requireInside = [&](int id) {
    if (!inRegion[static_cast<std::size_t>(id)]) {
      throw InputError(source + ": " + describeOwner(owner[static_cast<std::size_t>(id)]) + " lists vertex " +
                       std::to_string(id) +
                       ", which is outside the region; every stable or handle vertex must be in the region (the "
                       "vertices outside it never move).");
    }
  };
  for (const int id : stable) requireInside(id);
  for (const auto& group : handles) {
    for (const int id : group.vertices) requireInside(id);
  }
}

std::vector<int> Constraints::constrainedVertices() const {
  // A mark per id up to the largest: linear in the lists and that id, where sorting a million ids took 50 ms.
  int largest = -1;
  for (const int id : stable) largest = std::max(largest, id);
  for (const auto& group : handles) {
    for (const int id : group.vertices) largest = std::max(largest, id);
  }
  std::vector<char> listed(static_cast<std::size_t>(largest + 1), 0);
  std::size_t count = 0;
  const auto mark = [&](int id) {
    if (id < 0 || listed[static_cast<std::size_t>(id)]) return;
    listed[static_cast<std::size_t>(id)] = 1;
    ++count;
  };
  for (const int id : stable) mark(id);
  for (const auto& group : handles) {
    for (const int id : group.vertices) mark(id);
  }
  std::vector<int> ids;
  ids.reserve(count);
  for (int id = 0; id <= largest; ++id) {
    if (listed[static_cast<std::size_t>(id)]) ids.push_back(id);
  }
  return ids;
}

Eigen::Vector3d HandleGroup::start(std::size_t k, const Positions& rest) const {
  return startPositions.empty() ? Eigen::Vector3d(rest.row(vertices[k]).transpose()) : startPositions[k];
}

Eigen::Vector3d startCentroid(const HandleGroup& group, const Positions& rest) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < group.vertices.size(); ++k) sum += group.start(k, rest);
  return group.vertices.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(group.vertices.size()));
}

Positions Constraints::targets(const Positions& rest) const {
  const auto ids = constrainedVertices();
  Positions result(static_cast<Eigen::Index>(ids.size()), 3);
  std::vector<Eigen::Index> rows(ids.empty() ? 0 : static_cast<std::size_t>(ids.back()) + 1, -1);
  for (std::size_t k = 0; k < ids.size(); ++k) rows[static_cast<std::size_t>(ids[k])] = static_cast<Eigen::Index>(k);
  auto rowOf = [&](int id) { return rows[static_cast<std::size_t>(id)]; };
  for (std::size_t k = 0; k < stable.size(); ++k) {
    result.row(rowOf(stable[k])) =
        stablePositions.empty() ? Eigen::RowVector3d(rest.row(stable[k])) : stablePositions[k].transpose();
  }
  for (const auto& group : handles) {
    const Eigen::Vector3d center = group.motion.center ? *group.motion.center : startCentroid(group, rest);
    for (std::size_t k = 0; k < group.vertices.size(); ++k) {
      result.row(rowOf(group.vertices[k])) =
          (group.motion.linear * (group.start(k, rest) - center) + center + group.motion.translation).transpose();
    }
  }
  return result;
}

}  // namespace arap
