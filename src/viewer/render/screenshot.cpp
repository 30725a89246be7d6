// Screenshots: glReadPixels, flipped to top-down rows, written with stb_image_write.

#include "screenshot.h"

#include <epoxy/gl.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "arap/errors.h"

namespace arap::viewer {

void writeScreenshot(const std::filesystem::path& path, int width, int height) {
  std::vector<unsigned char> pixels(static_cast<size_t>(width) * height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  // OpenGL's rows run bottom-up; PNG's run top-down.
  const size_t stride = static_cast<size_t>(width) * 3;
  std::vector<unsigned char> flipped(pixels.size());
  for (int y = 0; y < height; ++y) {
    std::copy_n(pixels.data() + (height - 1 - y) * stride, stride, flipped.data() + y * stride);
  }
  // stb writes the file directly, so write beside the target and rename: a failed write leaves no half PNG.
  std::filesystem::path temporary = path;
  temporary += ".partial";
  if (!stbi_write_png(temporary.string().c_str(), width, height, 3, flipped.data(), static_cast<int>(stride))) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw OutputError("Cannot write the screenshot " + path.string() +
                      ": check that its folder exists and is writable.");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw OutputError("Cannot write the screenshot " + path.string() + ": renaming the temporary file failed.");
  }
}

std::filesystem::path nextScreenshotPath(const std::filesystem::path& folder) {
  for (int n = 1;; ++n) {
    char name[64];
    std::snprintf(name, sizeof name, "arap_screenshot_%03d.png", n);
    const std::filesystem::path candidate = folder / name;
    if (!std::filesystem::exists(candidate)) return candidate;
  }
}

}  // namespace arap::viewer
