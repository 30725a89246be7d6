#pragma once
/// Draws the mesh (lit surface, optional wireframe), the constrained vertices as markers, and screen overlays (brush
/// circle, selection box). Owns the GPU buffers; needs a current OpenGL 3.3 context.

#include <epoxy/gl.h>

#include <glm/glm.hpp>
#include <vector>

#include "arap/mesh.h"
#include "camera.h"
#include "gl_program.h"

namespace arap::viewer {

/// The vertex lists drawn as markers, each a list of vertex indices.
struct MarkerSets {
  std::vector<int> stable;          ///< Drawn red.
  std::vector<int> handles;         ///< Vertices of the other handle groups, drawn yellow.
  std::vector<int> currentHandles;  ///< Vertices of the current handle group, drawn larger in bright yellow.
};

/// GPU state of one mesh.
class MeshRenderer {
 public:
  /// Creates the buffers for `triangles` (#F by 3) over `vertexCount` vertices and compiles the shaders (throws
  /// std::runtime_error naming the shader file when one fails).
  MeshRenderer(const Triangles& triangles, int vertexCount);
  ~MeshRenderer();
  MeshRenderer(const MeshRenderer&) = delete;
  MeshRenderer& operator=(const MeshRenderer&) = delete;

  /// Recompiles every shader; on failure throws std::runtime_error and keeps the previous programs.
  void reloadShaders();

  /// Re-uploads positions (#V by 3) and their area-weighted normals; nothing else changes. Cost: O(#V + #F) on the
  /// CPU plus two buffer uploads of #V × 3 floats.
  void updatePositions(const Positions& positions);
  /// Re-uploads the marker index lists (only when the selection changed).
  void updateMarkers(const MarkerSets& markers);

  /// Draws the surface (and its wireframe when `wireframe`), then the markers, with `camera`'s matrices.
  void draw(const Camera& camera, bool wireframe, float markerSize);
  /// Draws `points` (in the space `transform` maps to clip space) as a GL_LINE_LOOP or GL_LINES, without depth test.
  void drawOverlay(const std::vector<glm::vec3>& points, GLenum mode, const glm::mat4& transform,
                   const glm::vec4& color);

 private:
  struct Programs {
    GlProgram surface;
    GlProgram marker;
    GlProgram line;
  };
  static Programs compilePrograms();
  void drawMarkers(GLuint buffer, GLsizei count, const glm::vec3& color, float size, const glm::mat4& modelView,
                   const glm::mat4& projection);

  Programs programs_;
  int vertexCount_ = 0;
  GLsizei indexCount_ = 0;
  GLuint vao_ = 0;
  GLuint positionBuffer_ = 0;
  GLuint normalBuffer_ = 0;
  GLuint indexBuffer_ = 0;
  GLuint markerVao_ = 0;
  GLuint markerBuffers_[3] = {0, 0, 0};  // stable, handles, current handles
  GLsizei markerCounts_[3] = {0, 0, 0};
  GLuint overlayVao_ = 0;
  GLuint overlayBuffer_ = 0;
  Triangles triangles_;
  std::vector<float> scratchPositions_;
  std::vector<float> scratchNormals_;
};

}  // namespace arap::viewer
