// Orbit camera. The orientation is a quaternion so repeated orbits do not drift the frame out of orthonormality.

#include "camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace arap::viewer {

namespace {
constexpr double kRadiansPerPixel = 0.008;
constexpr double kZoomPerStep = 0.85;     // Distance factor of one scroll step towards the scene.
constexpr double kFramingMargin = 1.15;   // Leaves a little space around a framed box.
}  // namespace

void Camera::setViewport(int width, int height) {
  width_ = std::max(width, 1);
  height_ = std::max(height, 1);
}

void Camera::frame(const glm::dvec3& lo, const glm::dvec3& hi) {
  sceneCenter_ = 0.5 * (lo + hi);
  sceneRadius_ = std::max(0.5 * glm::length(hi - lo), 1e-12);
  focus(lo, hi);
}

void Camera::focus(const glm::dvec3& lo, const glm::dvec3& hi) {
  target_ = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * glm::length(hi - lo), 1e-9 * sceneRadius_);
  // The bounding sphere must fit the narrower of the two fields of view.
  const double aspect = static_cast<double>(width_) / height_;
  const double halfVertical = 0.5 * kFieldOfView;
  const double halfHorizontal = std::atan(std::tan(halfVertical) * aspect);
  const double half = std::min(halfVertical, halfHorizontal);
  distance_ = kFramingMargin * radius / std::sin(half);
}

void Camera::resetOrientation() { orientation_ = glm::dquat(1.0, 0.0, 0.0, 0.0); }

void Camera::setView(ViewPreset preset) {
  const double quarter = 0.5 * M_PI;
  const glm::dvec3 x(1, 0, 0), y(0, 1, 0);
  switch (preset) {
    case ViewPreset::Front: orientation_ = glm::dquat(1.0, 0.0, 0.0, 0.0); break;
    case ViewPreset::Back: orientation_ = glm::angleAxis(2.0 * quarter, y); break;
    case ViewPreset::Right: orientation_ = glm::angleAxis(quarter, y); break;
    case ViewPreset::Left: orientation_ = glm::angleAxis(-quarter, y); break;
    case ViewPreset::Top: orientation_ = glm::angleAxis(-quarter, x); break;
    case ViewPreset::Bottom: orientation_ = glm::angleAxis(quarter, x); break;
  }
}

void Camera::lookFrom(const glm::dvec3& towardsViewer, const glm::dvec3& up) {
  // The camera-to-world rotation has the camera's x, y and z (towards the viewer) as columns.
  const glm::dmat3 frame(glm::cross(up, towardsViewer), up, towardsViewer);
  orientation_ = glm::normalize(glm::quat_cast(frame));
}

void Camera::orbit(double dx, double dy) {
  const glm::dquat yaw = glm::angleAxis(-dx * kRadiansPerPixel, glm::dvec3(0, 1, 0));
  const glm::dquat pitch = glm::angleAxis(-dy * kRadiansPerPixel, glm::dvec3(1, 0, 0));
  orientation_ = glm::normalize(yaw * orientation_ * pitch);
}

void Camera::pan(double dx, double dy) {
  const double scale = worldPerPixelAt(target_);
  target_ += (-dx * scale) * right() + (dy * scale) * up();
}

void Camera::zoomTowards(const glm::dvec2& pixel, double steps) {
  const double factor = std::pow(kZoomPerStep, steps);
  // A homothety about a point on the cursor's ray keeps that point under the cursor.
  const Ray ray = rayThroughPixel(pixel);
  const double along = distance_ / glm::dot(ray.direction, forward());
  const glm::dvec3 fixedPoint = ray.origin + along * ray.direction;
  target_ = fixedPoint + factor * (target_ - fixedPoint);
  distance_ *= factor;
}

glm::dvec3 Camera::right() const { return orientation_ * glm::dvec3(1, 0, 0); }
glm::dvec3 Camera::up() const { return orientation_ * glm::dvec3(0, 1, 0); }
glm::dvec3 Camera::forward() const { return orientation_ * glm::dvec3(0, 0, -1); }
glm::dvec3 Camera::eye() const { return target_ - distance_ * forward(); }

glm::dmat4 Camera::viewMatrix() const { return glm::lookAt(eye(), target_, up()); }

glm::dmat4 Camera::projectionMatrix() const {
  // Near and far planes hug the scene's bounding sphere (doubled: the shape deforms), with a floor so the eye may
  // enter it.
  const double centerDepth = glm::dot(sceneCenter_ - eye(), forward());
  const double zNear = std::max(centerDepth - 2.0 * sceneRadius_, 1e-3 * distance_);
  const double zFar = std::max(centerDepth + 2.0 * sceneRadius_, 2.0 * zNear);
  const double aspect = static_cast<double>(width_) / height_;
  if (orthographic_) {
    const double halfHeight = distance_ * std::tan(0.5 * kFieldOfView);
    return glm::ortho(-halfHeight * aspect, halfHeight * aspect, -halfHeight, halfHeight, zNear, zFar);
  }
  return glm::perspective(kFieldOfView, aspect, zNear, zFar);
}

Ray Camera::rayThroughPixel(const glm::dvec2& pixel) const {
  const glm::dvec3 onFar = unproject(glm::dvec3(pixel, 1.0));
  Ray ray;
  ray.origin = viewpointOf(onFar);
  ray.direction = orthographic_ ? forward() : glm::normalize(onFar - ray.origin);
  return ray;
}

glm::dvec3 Camera::viewpointOf(const glm::dvec3& point) const {
  if (!orthographic_) return eye();
  return point - glm::dot(point - eye(), forward()) * forward();
}

glm::dvec3 Camera::project(const glm::dvec3& point) const {
  const glm::dvec4 clip = projectionMatrix() * viewMatrix() * glm::dvec4(point, 1.0);
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {0.5 * (ndc.x + 1.0) * width_, 0.5 * (1.0 - ndc.y) * height_, 0.5 * (ndc.z + 1.0)};
}

glm::dvec3 Camera::unproject(const glm::dvec3& pixelAndDepth) const {
  const glm::dvec4 ndc(2.0 * pixelAndDepth.x / width_ - 1.0, 1.0 - 2.0 * pixelAndDepth.y / height_,
                       2.0 * pixelAndDepth.z - 1.0, 1.0);
  const glm::dvec4 world = glm::inverse(projectionMatrix() * viewMatrix()) * ndc;
  return glm::dvec3(world) / world.w;
}

double Camera::worldPerPixelAt(const glm::dvec3& point) const {
  const double depth = orthographic_ ? distance_ : std::max(glm::dot(point - eye(), forward()), 1e-12);
  return 2.0 * depth * std::tan(0.5 * kFieldOfView) / height_;
}

}  // namespace arap::viewer
