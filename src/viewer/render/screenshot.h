#pragma once
/// PNG screenshots of the viewer's framebuffer. Needs a current OpenGL context.

#include <filesystem>

namespace arap::viewer {

/// Reads the `width` by `height` pixels of the current read buffer (call after drawing, before swapping) and writes
/// them to `path` as an 8-bit RGB PNG. Throws OutputError naming the path when the file cannot be written.
void writeScreenshot(const std::filesystem::path& path, int width, int height);

/// The first `arap_screenshot_NNN.png` in `folder` that does not exist yet.
std::filesystem::path nextScreenshotPath(const std::filesystem::path& folder);

}  // namespace arap::viewer
