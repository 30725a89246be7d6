// The gizmo's shape, hit-testing and drag arithmetic.

#include "gizmo.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace arap::viewer {
namespace {

constexpr double kHitPixels = 7.0;                     // How near the pointer must be to a line.
constexpr double kPlaneNear = 0.25, kPlaneFar = 0.45;  // The squares, as fractions of the arm.
constexpr double kRingRadius = 0.8;                    // Of the arm.
constexpr int kRingSegments = 48;
constexpr double kHeadLength = 0.18, kHeadWidth = 0.07;  // Arrow heads, of the arm.
constexpr double kParallel = 1e-3;                       // |cos| below which a ray is taken as parallel to a plane.
constexpr double kInPlane = 1e-9;  // |cos| of an axis and a plane's normal below which the axis lies in the plane.

glm::dvec3 toGlm(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d toEigen(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
Eigen::Vector3d unit(int axis) { return Eigen::Vector3d::Unit(axis); }

glm::dvec2 pixelOf(const Camera& camera, const Eigen::Vector3d& point) {
  return glm::dvec2(camera.project(toGlm(point)));
}

double distanceToSegment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  const double t = length2 > 0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// The ring about `axis`: a point at angle `angle` (radians).
Eigen::Vector3d ringPoint(const Eigen::Vector3d& center, int axis, double radius, double angle) {
  const Eigen::Vector3d u = unit((axis + 1) % 3), v = unit((axis + 2) % 3);
  return center + radius * (std::cos(angle) * u + std::sin(angle) * v);
}

// The square in the plane normal to `axis`, corners in order.
std::vector<Eigen::Vector3d> planeSquare(const Eigen::Vector3d& center, int axis, double arm) {
  const Eigen::Vector3d u = unit((axis + 1) % 3), v = unit((axis + 2) % 3);
  const double a = kPlaneNear * arm, b = kPlaneFar * arm;
  return {center + a * u + a * v, center + b * u + a * v, center + b * u + b * v, center + a * u + b * v};
}

bool insideConvex(const glm::dvec2& p, const std::vector<glm::dvec2>& polygon) {
  double sign = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec2 e = polygon[(i + 1) % polygon.size()] - polygon[i];
    const glm::dvec2 w = p - polygon[i];
    const double cross = e.x * w.y - e.y * w.x;
    if (cross == 0) continue;
    if (sign == 0) sign = cross;
    if ((cross > 0) != (sign > 0)) return false;
  }
  return true;
}

}  // namespace

bool GizmoPlacement::shows(const GizmoPart& part) const {
  if (!planeNormal) return true;
  const double along = std::abs(planeNormal->dot(unit(part.axis)));
  return part.kind == GizmoPart::Kind::Arrow ? along <= kInPlane : along >= 1.0 - kInPlane;
}

double GizmoPlacement::armLength(const Camera& camera) const {
  return armPixels * camera.worldPerPixelAt(toGlm(center));
}

std::vector<GizmoSegment> gizmoSegments(const Camera& camera, const GizmoPlacement& placement,
                                        std::optional<GizmoPart> highlight) {
  const double arm = placement.armLength(camera);
  const Eigen::Vector3d& c = placement.center;
  const Eigen::Vector3d towardsViewer = -toEigen(camera.forward());
  std::vector<GizmoSegment> segments;
  const auto lit = [&](GizmoPart::Kind kind, int axis) { return highlight && *highlight == GizmoPart{kind, axis}; };
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d a = unit(axis);
    if (placement.shows({GizmoPart::Kind::Arrow, axis})) {
      const bool arrowLit = lit(GizmoPart::Kind::Arrow, axis);
      const Eigen::Vector3d tip = c + arm * a;
      segments.push_back({c, tip, axis, arrowLit});
      // The head: two barbs in the plane facing the viewer as much as the axis allows.
      Eigen::Vector3d side = a.cross(towardsViewer);
      if (side.norm() < 1e-6) side = unit((axis + 1) % 3);
      side.normalize();
      const Eigen::Vector3d base = tip - kHeadLength * arm * a;
      segments.push_back({tip, base + kHeadWidth * arm * side, axis, arrowLit});
      segments.push_back({tip, base - kHeadWidth * arm * side, axis, arrowLit});
    }
    if (placement.shows({GizmoPart::Kind::Plane, axis})) {
      const auto square = planeSquare(c, axis, arm);
      const bool planeLit = lit(GizmoPart::Kind::Plane, axis);
      for (size_t i = 0; i < square.size(); ++i) segments.push_back({square[i], square[(i + 1) % 4], axis, planeLit});
    }
    if (!placement.shows({GizmoPart::Kind::Ring, axis})) continue;
    const bool ringLit = lit(GizmoPart::Kind::Ring, axis);
    for (int i = 0; i < kRingSegments; ++i) {
      const double t0 = 2 * M_PI * i / kRingSegments, t1 = 2 * M_PI * (i + 1) / kRingSegments;
      segments.push_back(
          {ringPoint(c, axis, kRingRadius * arm, t0), ringPoint(c, axis, kRingRadius * arm, t1), axis, ringLit});
    }
  }
  return segments;
}

std::optional<GizmoPart> hitGizmo(const Camera& camera, const GizmoPlacement& placement, const glm::dvec2& pixel) {
  const double arm = placement.armLength(camera);
  const Eigen::Vector3d& c = placement.center;
  for (int axis = 0; axis < 3; ++axis) {
    if (!placement.shows({GizmoPart::Kind::Plane, axis})) continue;
    std::vector<glm::dvec2> square;
    for (const auto& corner : planeSquare(c, axis, arm)) square.push_back(pixelOf(camera, corner));
    if (insideConvex(pixel, square)) return GizmoPart{GizmoPart::Kind::Plane, axis};
  }
  const glm::dvec2 center = pixelOf(camera, c);
  for (int axis = 0; axis < 3; ++axis) {
    if (!placement.shows({GizmoPart::Kind::Arrow, axis})) continue;
    if (distanceToSegment(pixel, center, pixelOf(camera, c + arm * unit(axis))) <= kHitPixels &&
        glm::length(pixel - center) > kHitPixels) {
      return GizmoPart{GizmoPart::Kind::Arrow, axis};
    }
  }
  std::optional<GizmoPart> nearest;
  double best = kHitPixels;
  for (int axis = 0; axis < 3; ++axis) {
    if (!placement.shows({GizmoPart::Kind::Ring, axis})) continue;
    for (int i = 0; i < kRingSegments; ++i) {
      const double t0 = 2 * M_PI * i / kRingSegments, t1 = 2 * M_PI * (i + 1) / kRingSegments;
      const double d = distanceToSegment(pixel, pixelOf(camera, ringPoint(c, axis, kRingRadius * arm, t0)),
                                         pixelOf(camera, ringPoint(c, axis, kRingRadius * arm, t1)));
      if (d <= best) {
        best = d;
        nearest = GizmoPart{GizmoPart::Kind::Ring, axis};
      }
    }
  }
  return nearest;
}

GizmoDrag::GizmoDrag(const Camera& camera, const GizmoPlacement& placement, GizmoPart part, const glm::dvec2& pixel)
    : part_(part), center_(placement.center), axis_(unit(part.axis)) {
  total_.axis = axis_;
  if (part_.kind == GizmoPart::Kind::Arrow) {
    if (const auto t = parameterOnAxis(camera, pixel)) {
      lastParameter_ = *t;
      started_ = true;
    }
  } else if (const auto p = pointOnPlane(camera, pixel)) {
    lastPoint_ = *p;
    const Eigen::Vector3d v = *p - center_;
    lastAngle_ = std::atan2(axis_.dot(Eigen::Vector3d::Unit((part.axis + 1) % 3).cross(v)),
                            Eigen::Vector3d::Unit((part.axis + 1) % 3).dot(v));
    started_ = true;
  }
}

std::optional<double> GizmoDrag::parameterOnAxis(const Camera& camera, const glm::dvec2& pixel) const {
  // The point of the axis line nearest the pointer's ray: minimise |c + t a − o − s d| over t and s.
  const Ray ray = camera.rayThroughPixel(pixel);
  const Eigen::Vector3d o = toEigen(ray.origin), d = toEigen(ray.direction);
  const Eigen::Vector3d w = center_ - o;
  const double b = axis_.dot(d);
  const double denominator = 1.0 - b * b;
  if (denominator < kParallel) return std::nullopt;  // The arrow points along the ray.
  return (b * d.dot(w) - axis_.dot(w)) / denominator;
}

std::optional<Eigen::Vector3d> GizmoDrag::pointOnPlane(const Camera& camera, const glm::dvec2& pixel) const {
  const Ray ray = camera.rayThroughPixel(pixel);
  const Eigen::Vector3d o = toEigen(ray.origin), d = toEigen(ray.direction);
  const double along = axis_.dot(d);
  if (std::abs(along) < kParallel) return std::nullopt;  // The plane is seen edge-on.
  return o + (axis_.dot(center_ - o) / along) * d;
}

GizmoMotion GizmoDrag::moveTo(const Camera& camera, const glm::dvec2& pixel) {
  GizmoMotion step;
  step.axis = axis_;
  if (part_.kind == GizmoPart::Kind::Arrow) {
    const auto t = parameterOnAxis(camera, pixel);
    if (!t) return step;
    if (started_) step.translation = (*t - lastParameter_) * axis_;
    lastParameter_ = *t;
  } else {
    const auto p = pointOnPlane(camera, pixel);
    if (!p) return step;
    if (part_.kind == GizmoPart::Kind::Plane) {
      if (started_) step.translation = *p - lastPoint_;
    } else {
      const Eigen::Vector3d u = Eigen::Vector3d::Unit((part_.axis + 1) % 3);
      const Eigen::Vector3d v = *p - center_;
      const double angle = std::atan2(axis_.dot(u.cross(v)), u.dot(v));
      double sweep = angle - lastAngle_;
      if (sweep > M_PI) sweep -= 2 * M_PI;
      if (sweep < -M_PI) sweep += 2 * M_PI;
      if (started_) step.degrees = sweep * 180.0 / M_PI;
      lastAngle_ = angle;
    }
    lastPoint_ = *p;
  }
  started_ = true;
  total_.translation += step.translation;
  total_.degrees += step.degrees;
  return step;
}

}  // namespace arap::viewer
