/// libFuzzer target for readSurveyConstraints (deformation-survey .sel + .def).
///
/// Input layout: SEL '\0' DEF ['\0' VERTEX_COUNT]. The .sel and .def files are the bytes before and after the first
/// NUL; an optional second NUL is followed by the mesh's vertex count in decimal (any int, negative included). Without
/// it the count is the number of statuses in the .sel, so that mutations of a valid seed reach the .def reader.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "arap/selection_io.h"
#include "fuzz_input.h"

namespace {

/// White-space separated words outside '#' comment lines: what readSurveyConstraints counts as statuses.
int statusCount(std::string_view sel) {
  int count = 0;
  while (!sel.empty()) {
    const auto end = sel.find('\n');
    std::string_view line = sel.substr(0, end);
    sel = end == std::string_view::npos ? std::string_view() : sel.substr(end + 1);
    constexpr std::string_view kSpace = " \t\r\f\v";
    auto at = line.find_first_not_of(kSpace);
    if (at == std::string_view::npos || line[at] == '#') continue;
    while (at != std::string_view::npos) {
      ++count;
      at = line.find_first_not_of(kSpace, line.find_first_of(kSpace, at));
    }
  }
  return count;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [sel, rest] = arap::fuzz::splitAt({reinterpret_cast<const char*>(data), size}, '\0');
  const auto [def, countText] = arap::fuzz::splitAt(rest, '\0');
  int vertexCount = statusCount(sel);
  if (!countText.empty()) {
    int parsed = 0;
    const auto result = std::from_chars(countText.data(), countText.data() + countText.size(), parsed);
    if (result.ec == std::errc()) vertexCount = parsed;
  }
  const auto selPath = arap::fuzz::writeScratchFile("input.sel", sel);
  const auto defPath = arap::fuzz::writeScratchFile("input.def", def);
  arap::fuzz::expectReturnOrInputError([&] { arap::readSurveyConstraints(selPath, defPath, vertexCount); });
  return 0;
}
