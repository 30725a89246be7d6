// Mesh drawing. The index buffer is uploaded once; a deformation re-uploads only positions and normals.

#include "mesh_renderer.h"

#include <Eigen/Geometry>
#include <glm/gtc/matrix_inverse.hpp>

namespace arap::viewer {

namespace {
const glm::vec3 kSurfaceColor(0.62f, 0.70f, 0.82f);
const glm::vec3 kStableColor(0.92f, 0.12f, 0.10f);
const glm::vec3 kHandleColor(0.95f, 0.80f, 0.10f);
const glm::vec3 kCurrentHandleColor(1.0f, 1.0f, 0.25f);
const glm::vec4 kWireColor(0.10f, 0.12f, 0.16f, 1.0f);
constexpr float kMarkerDepthBias = 0.002f;  // In clip-space depth; enough to clear the surface's own fragments.
constexpr float kWireDepthBias = 0.0005f;

void bindFloat3(GLuint buffer, GLuint location) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
}
}  // namespace

MeshRenderer::Programs MeshRenderer::compilePrograms() {
  Programs programs;
  programs.surface = GlProgram("surface.vert", "surface.frag");
  programs.marker = GlProgram("marker.vert", "marker.frag");
  programs.line = GlProgram("line.vert", "line.frag");
  return programs;
}

MeshRenderer::MeshRenderer(const Triangles& triangles, int vertexCount)
    : programs_(compilePrograms()), vertexCount_(vertexCount), triangles_(triangles) {
  indexCount_ = static_cast<GLsizei>(3 * triangles.rows());
  std::vector<unsigned> indices(static_cast<size_t>(indexCount_));
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) indices[3 * f + k] = static_cast<unsigned>(triangles(f, k));
  }
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &positionBuffer_);
  glGenBuffers(1, &normalBuffer_);
  glGenBuffers(1, &indexBuffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, positionBuffer_);
  glBufferData(GL_ARRAY_BUFFER, 3 * sizeof(float) * vertexCount_, nullptr, GL_DYNAMIC_DRAW);
  bindFloat3(positionBuffer_, 0);
  glBindBuffer(GL_ARRAY_BUFFER, normalBuffer_);
  glBufferData(GL_ARRAY_BUFFER, 3 * sizeof(float) * vertexCount_, nullptr, GL_DYNAMIC_DRAW);
  bindFloat3(normalBuffer_, 1);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof(unsigned) * indices.size(), indices.data(), GL_STATIC_DRAW);

  // Markers share the position buffer; each marker set is its own element buffer bound at draw time.
  glGenVertexArrays(1, &markerVao_);
  glBindVertexArray(markerVao_);
  bindFloat3(positionBuffer_, 0);
  glGenBuffers(3, markerBuffers_);

  glGenVertexArrays(1, &overlayVao_);
  glGenBuffers(1, &overlayBuffer_);
  glBindVertexArray(overlayVao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlayBuffer_);
  bindFloat3(overlayBuffer_, 0);
  glBindVertexArray(0);
}

MeshRenderer::~MeshRenderer() {
  glDeleteBuffers(3, markerBuffers_);
  glDeleteBuffers(1, &overlayBuffer_);
  glDeleteBuffers(1, &indexBuffer_);
  glDeleteBuffers(1, &normalBuffer_);
  glDeleteBuffers(1, &positionBuffer_);
  glDeleteVertexArrays(1, &overlayVao_);
  glDeleteVertexArrays(1, &markerVao_);
  glDeleteVertexArrays(1, &vao_);
}

void MeshRenderer::reloadShaders() { programs_ = compilePrograms(); }

void MeshRenderer::updatePositions(const Positions& positions) {
  scratchPositions_.resize(static_cast<size_t>(3 * vertexCount_));
  for (int v = 0; v < vertexCount_; ++v) {
    for (int k = 0; k < 3; ++k) scratchPositions_[3 * v + k] = static_cast<float>(positions(v, k));
  }
  // Summing unnormalised face normals weights each face by its area.
  Positions normals = Positions::Zero(vertexCount_, 3);
  for (Eigen::Index f = 0; f < triangles_.rows(); ++f) {
    const Eigen::Vector3d a = positions.row(triangles_(f, 0));
    const Eigen::Vector3d b = positions.row(triangles_(f, 1));
    const Eigen::Vector3d c = positions.row(triangles_(f, 2));
    const Eigen::RowVector3d n = (b - a).cross(c - a).transpose();
    for (int k = 0; k < 3; ++k) normals.row(triangles_(f, k)) += n;
  }
  scratchNormals_.resize(scratchPositions_.size());
  for (int v = 0; v < vertexCount_; ++v) {
    const double length = normals.row(v).norm();
    for (int k = 0; k < 3; ++k) {
      scratchNormals_[3 * v + k] = length > 0 ? static_cast<float>(normals(v, k) / length) : 0.f;
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, positionBuffer_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(float) * scratchPositions_.size(), scratchPositions_.data());
  glBindBuffer(GL_ARRAY_BUFFER, normalBuffer_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(float) * scratchNormals_.size(), scratchNormals_.data());
}

void MeshRenderer::updateMarkers(const MarkerSets& markers) {
  const std::vector<int>* lists[3] = {&markers.stable, &markers.handles, &markers.currentHandles};
  glBindVertexArray(0);
  for (int i = 0; i < 3; ++i) {
    glBindBuffer(GL_ARRAY_BUFFER, markerBuffers_[i]);
    glBufferData(GL_ARRAY_BUFFER, sizeof(int) * lists[i]->size(), lists[i]->data(), GL_DYNAMIC_DRAW);
    markerCounts_[i] = static_cast<GLsizei>(lists[i]->size());
  }
}

void MeshRenderer::drawMarkers(GLuint buffer, GLsizei count, const glm::vec3& color, float size,
                               const glm::mat4& modelView, const glm::mat4& projection) {
  if (count == 0) return;
  programs_.marker.use();
  programs_.marker.set("u_modelView", modelView);
  programs_.marker.set("u_projection", projection);
  programs_.marker.set("u_pointSize", size);
  programs_.marker.set("u_depthBias", kMarkerDepthBias);
  programs_.marker.set("u_color", color);
  glBindVertexArray(markerVao_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
  glDrawElements(GL_POINTS, count, GL_UNSIGNED_INT, nullptr);
}

void MeshRenderer::draw(const Camera& camera, bool wireframe, float markerSize) {
  const glm::mat4 modelView(camera.viewMatrix());
  const glm::mat4 projection(camera.projectionMatrix());
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_PROGRAM_POINT_SIZE);

  programs_.surface.use();
  programs_.surface.set("u_modelView", modelView);
  programs_.surface.set("u_projection", projection);
  programs_.surface.set("u_normalMatrix", glm::mat3(glm::inverseTranspose(modelView)));
  programs_.surface.set("u_color", kSurfaceColor);
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);

  if (wireframe) {
    programs_.line.use();
    programs_.line.set("u_transform", projection * modelView);
    programs_.line.set("u_depthBias", kWireDepthBias);
    programs_.line.set("u_color", kWireColor);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }

  drawMarkers(markerBuffers_[0], markerCounts_[0], kStableColor, markerSize, modelView, projection);
  drawMarkers(markerBuffers_[1], markerCounts_[1], kHandleColor, markerSize, modelView, projection);
  drawMarkers(markerBuffers_[2], markerCounts_[2], kCurrentHandleColor, 1.4f * markerSize, modelView, projection);
  glBindVertexArray(0);
}

void MeshRenderer::drawOverlay(const std::vector<glm::vec3>& points, GLenum mode, const glm::mat4& transform,
                               const glm::vec4& color) {
  if (points.empty()) return;
  glDisable(GL_DEPTH_TEST);
  programs_.line.use();
  programs_.line.set("u_transform", transform);
  programs_.line.set("u_depthBias", 0.f);
  programs_.line.set("u_color", color);
  glBindVertexArray(overlayVao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlayBuffer_);
  glBufferData(GL_ARRAY_BUFFER, sizeof(glm::vec3) * points.size(), points.data(), GL_STREAM_DRAW);
  glDrawArrays(mode, 0, static_cast<GLsizei>(points.size()));
  glBindVertexArray(0);
  glEnable(GL_DEPTH_TEST);
}

}  // namespace arap::viewer
