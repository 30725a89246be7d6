#include "file_layout.h"

#include "text_file.h"

namespace arap {

std::shared_ptr<FileLayout> readLayout(const std::filesystem::path& path, decltype(FileLayout::details) details) {
  auto layout = std::make_shared<FileLayout>();
  layout->text = readWholeFile(path);
  layout->details = std::move(details);
  return layout;
}

}  // namespace arap
