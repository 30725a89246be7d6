#pragma once
/// An orbiting camera for the viewer, perspective or orthographic, in mesh coordinates. GL-free (GLM only) so it is
/// unit-tested.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace arap::viewer {

/// A ray in mesh coordinates; `direction` has unit length.
struct Ray {
  glm::dvec3 origin{0.0};     ///< The eye.
  glm::dvec3 direction{0.0};  ///< Unit direction through the pixel.
};

/// The six axis views, named as a modeller names them for a mesh with +Y up and +Z towards the viewer.
enum class ViewPreset {
  Front,   ///< From +Z, looking along −Z, +Y up (the first view).
  Back,    ///< From −Z.
  Left,    ///< From −X.
  Right,   ///< From +X.
  Top,     ///< From +Y, looking down, −Z up.
  Bottom,  ///< From −Y, looking up, +Z up.
};

/// A camera orbiting a target point. Pixels are window coordinates: x to the right, y down, (0, 0) at
/// the top-left corner of the viewport, as GLFW reports the cursor.
class Camera {
 public:
  /// Sets the viewport size in pixels (both at least 1).
  void setViewport(int width, int height);
  /// The viewport size in pixels.
  int width() const { return width_; }
  int height() const { return height_; }

  /// Frames the axis-aligned box [lo, hi] so all of it is visible, keeping the viewing direction; the box is the
  /// scene, whose bounding sphere (doubled) sets the near and far planes.
  void frame(const glm::dvec3& lo, const glm::dvec3& hi);
  /// Frames the box [lo, hi] as frame() does, keeping the scene (and its near and far planes): for zooming onto a
  /// part of the mesh without clipping the rest.
  void focus(const glm::dvec3& lo, const glm::dvec3& hi);
  /// Looks along −Z with +Y up (the first view).
  void resetOrientation();
  /// Looks from one of the six axis directions at the same target and distance.
  void setView(ViewPreset preset);
  /// Looks at the target from the side `towardsViewer` points to (the viewing direction is its opposite), with
  /// `up` up on screen; both are unit and orthogonal, in mesh coordinates. For the 2D view of a flat mesh.
  void lookFrom(const glm::dvec3& towardsViewer, const glm::dvec3& up);

  /// Orthographic: parallel rays, showing at the target's distance what the perspective view shows there (so
  /// toggling keeps the framing at the target). Default perspective.
  bool orthographic() const { return orthographic_; }
  void setOrthographic(bool orthographic) { orthographic_ = orthographic; }

  /// Turntable orbit about the target by a cursor motion of (dx, dy) pixels: yaw about world +Y, pitch about the
  /// camera's right axis.
  void orbit(double dx, double dy);
  /// Moves the target and eye in the view plane so the point under the cursor follows a motion of (dx, dy) pixels.
  void pan(double dx, double dy);
  /// Zooms by `steps` scroll steps (positive = closer), keeping the point under `pixel` fixed on screen.
  void zoomTowards(const glm::dvec2& pixel, double steps);

  /// World-to-eye and eye-to-clip matrices (OpenGL conventions).
  glm::dmat4 viewMatrix() const;
  glm::dmat4 projectionMatrix() const;

  /// The eye, the target and the camera frame: unit right, up, and forward (the viewing direction), in mesh
  /// coordinates.
  glm::dvec3 eye() const;
  const glm::dvec3& target() const { return target_; }
  glm::dvec3 right() const;
  glm::dvec3 up() const;
  glm::dvec3 forward() const;
  /// Distance from the eye to the target, in mesh units.
  double distance() const { return distance_; }

  /// The ray from the eye through `pixel` (orthographic: from the eye's plane, along forward()).
  Ray rayThroughPixel(const glm::dvec2& pixel) const;
  /// Where the line of sight to `point` starts: the eye, or (orthographic) the point's foot on the eye's plane.
  glm::dvec3 viewpointOf(const glm::dvec3& point) const;
  /// The pixel of a point and its window depth in [0, 1] (0 at the near plane); depth outside [0, 1] means the
  /// point is clipped.
  glm::dvec3 project(const glm::dvec3& point) const;
  /// The inverse of project(): the point at window depth `pixelAndDepth.z` under pixel (x, y).
  glm::dvec3 unproject(const glm::dvec3& pixelAndDepth) const;
  /// Mesh units per pixel at the depth of `point` (for sizing on-screen circles and drags).
  double worldPerPixelAt(const glm::dvec3& point) const;

  /// Vertical field of view in radians.
  static constexpr double kFieldOfView = 0.7853981633974483;  // 45°

 private:
  glm::dvec3 target_{0.0};
  double distance_ = 3.0;
  glm::dvec3 sceneCenter_{0.0};
  double sceneRadius_ = 1.0;
  glm::dquat orientation_{1.0, 0.0, 0.0, 0.0};  // Camera-to-world rotation; identity looks along −Z.
  int width_ = 1;
  int height_ = 1;
  bool orthographic_ = false;
};

}  // namespace arap::viewer
