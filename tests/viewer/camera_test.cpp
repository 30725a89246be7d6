// The orbit camera: pixel rays, project/unproject, framing, zoom, the axis views and the orthographic view.

#include "camera.h"

#include <gtest/gtest.h>

namespace arap::viewer {
namespace {

constexpr double kTolerance = 1e-9;  // Double-precision matrix round trips on unit-sized scenes.

Camera framedCamera() {
  Camera camera;
  camera.setViewport(800, 600);
  camera.frame({0, 0, 0}, {1, 2, 0.5});
  return camera;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(Camera, FirstViewLooksAlongMinusZWithYUp) {
  const Camera camera = framedCamera();
  expectNear(camera.forward(), {0, 0, -1}, kTolerance);
  expectNear(camera.up(), {0, 1, 0}, kTolerance);
  expectNear(camera.right(), {1, 0, 0}, kTolerance);
}

TEST(Camera, RayThroughTheCentrePixelHitsTheTarget) {
  const Camera camera = framedCamera();
  const Ray ray = camera.rayThroughPixel({400, 300});
  expectNear(ray.direction, camera.forward(), kTolerance);
  const glm::dvec3 onRay = ray.origin + camera.distance() * ray.direction;
  expectNear(onRay, camera.target(), 1e-9);
}

TEST(Camera, PixelRayPassesThroughThePointProjectedThere) {
  Camera camera = framedCamera();
  camera.orbit(37, -21);
  for (const glm::dvec3 point : {glm::dvec3(0, 0, 0), glm::dvec3(1, 2, 0.5), glm::dvec3(0.3, 1.7, 0.1)}) {
    const glm::dvec3 pixel = camera.project(point);
    const Ray ray = camera.rayThroughPixel({pixel.x, pixel.y});
    const double along = glm::dot(point - ray.origin, ray.direction);
    expectNear(ray.origin + along * ray.direction, point, 1e-9);
  }
}

TEST(Camera, ProjectAndUnprojectAreInverse) {
  Camera camera = framedCamera();
  camera.orbit(-80, 45);
  camera.pan(12, -7);
  for (const glm::dvec3 point : {glm::dvec3(0, 0, 0), glm::dvec3(1, 2, 0.5), glm::dvec3(0.9, 0.1, 0.2)}) {
    expectNear(camera.unproject(camera.project(point)), point, 1e-7);
  }
  // A pixel at the top-left corner has y = 0: the top of the screen is up.
  const glm::dvec3 higher = camera.project(camera.target() + 0.1 * camera.up());
  EXPECT_LT(higher.y, 300.0);
}

TEST(Camera, FramingShowsEveryCornerOfTheBox) {
  for (const glm::dvec3 hi : {glm::dvec3(1, 2, 0.5), glm::dvec3(30, 150, 30), glm::dvec3(1e-3, 1e-3, 1e-3)}) {
    Camera camera;
    camera.setViewport(1280, 800);
    camera.frame({0, 0, 0}, hi);
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 point((corner & 1) ? hi.x : 0, (corner & 2) ? hi.y : 0, (corner & 4) ? hi.z : 0);
      const glm::dvec3 pixel = camera.project(point);
      EXPECT_GT(pixel.x, 0);
      EXPECT_LT(pixel.x, 1280);
      EXPECT_GT(pixel.y, 0);
      EXPECT_LT(pixel.y, 800);
      EXPECT_GT(pixel.z, 0);
      EXPECT_LT(pixel.z, 1);
    }
  }
}

TEST(Camera, ZoomKeepsThePointUnderTheCursor) {
  Camera camera = framedCamera();
  const glm::dvec2 cursor(650, 120);
  const Ray before = camera.rayThroughPixel(cursor);
  const double distanceBefore = camera.distance();
  camera.zoomTowards(cursor, 3);
  const Ray after = camera.rayThroughPixel(cursor);
  EXPECT_LT(camera.distance(), distanceBefore);
  // The same world line lies under the cursor: the new eye is on the old ray and the directions agree.
  expectNear(after.direction, before.direction, 1e-9);
  const glm::dvec3 offset = after.origin - before.origin;
  expectNear(offset, glm::dot(offset, before.direction) * before.direction, 1e-9);
}

TEST(Camera, OrbitKeepsTheFrameOrthonormal) {
  Camera camera = framedCamera();
  for (int i = 0; i < 200; ++i) camera.orbit(13, 7);
  EXPECT_NEAR(glm::length(camera.right()), 1, 1e-9);
  EXPECT_NEAR(glm::dot(camera.right(), camera.up()), 0, 1e-9);
  EXPECT_NEAR(glm::dot(camera.up(), camera.forward()), 0, 1e-9);
  EXPECT_NEAR(glm::length(camera.eye() - camera.target()), camera.distance(), 1e-9);
}

TEST(Camera, AxisViewsLookFromTheirAxisWithAnUprightFrame) {
  Camera camera = framedCamera();
  struct Expected {
    ViewPreset preset;
    glm::dvec3 forward, up;
  };
  const Expected views[] = {
      {ViewPreset::Front, {0, 0, -1}, {0, 1, 0}}, {ViewPreset::Back, {0, 0, 1}, {0, 1, 0}},
      {ViewPreset::Right, {-1, 0, 0}, {0, 1, 0}}, {ViewPreset::Left, {1, 0, 0}, {0, 1, 0}},
      {ViewPreset::Top, {0, -1, 0}, {0, 0, -1}},  {ViewPreset::Bottom, {0, 1, 0}, {0, 0, 1}},
  };
  for (const Expected& view : views) {
    SCOPED_TRACE(static_cast<int>(view.preset));
    camera.orbit(37, -12);  // From anywhere.
    camera.setView(view.preset);
    expectNear(camera.forward(), view.forward, kTolerance);
    expectNear(camera.up(), view.up, kTolerance);
    expectNear(glm::cross(camera.right(), camera.up()), -camera.forward(), kTolerance);  // Right-handed.
    expectNear(camera.eye(), camera.target() - camera.distance() * view.forward, kTolerance);
  }
}

TEST(Camera, OrthographicRaysAreParallelAndHitWhatIsProjectedUnderThem) {
  Camera camera = framedCamera();
  camera.orbit(25, 40);
  const double perspectiveScale = camera.worldPerPixelAt(camera.target());
  camera.setOrthographic(true);
  // The same scale at the target, and at any depth.
  EXPECT_NEAR(camera.worldPerPixelAt(camera.target()), perspectiveScale, kTolerance);
  EXPECT_NEAR(camera.worldPerPixelAt(camera.target() + 0.7 * camera.forward()), perspectiveScale, kTolerance);
  for (const glm::dvec3& point : {glm::dvec3(0.2, 1.5, 0.1), glm::dvec3(1, 0, 0.5), glm::dvec3(0.5, 1, 0.25)}) {
    const glm::dvec3 pixel = camera.project(point);
    const Ray ray = camera.rayThroughPixel({pixel.x, pixel.y});
    expectNear(ray.direction, camera.forward(), kTolerance);
    // The ray passes through the point, starting from the point's foot on the eye's plane.
    const glm::dvec3 offset = point - ray.origin;
    expectNear(offset - glm::dot(offset, ray.direction) * ray.direction, {0, 0, 0}, 1e-9);
    expectNear(camera.viewpointOf(point), ray.origin, 1e-9);
    // Moving the point along the view keeps its pixel.
    const glm::dvec3 deeper = camera.project(point + 0.3 * camera.forward());
    EXPECT_NEAR(deeper.x, pixel.x, 1e-6);
    EXPECT_NEAR(deeper.y, pixel.y, 1e-6);
  }
  camera.setOrthographic(false);
  expectNear(camera.viewpointOf({1, 2, 3}), camera.eye(), kTolerance);
}

TEST(Camera, LookFromFacesThePlaneWithTheGivenUp) {
  Camera camera = framedCamera();
  const glm::dvec3 normal = glm::normalize(glm::dvec3(1, 2, 2)), up = glm::normalize(glm::dvec3(-2, 1, 0));
  camera.lookFrom(normal, up);
  expectNear(camera.forward(), -normal, kTolerance);
  expectNear(camera.up(), up, kTolerance);
  expectNear(camera.right(), glm::cross(up, normal), kTolerance);
  // The front view, asked for this way, is the first view.
  camera.lookFrom({0, 0, 1}, {0, 1, 0});
  expectNear(camera.forward(), {0, 0, -1}, kTolerance);
  expectNear(camera.right(), {1, 0, 0}, kTolerance);
}

}  // namespace
}  // namespace arap::viewer
