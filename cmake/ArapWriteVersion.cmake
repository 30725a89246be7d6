# Run at build time (cmake -P): writes OUTPUT, the definitions of arap::version() and arap::buildCommit(), from
# VERSION and the git commit of SOURCE_DIR ("+" after it when tracked files have changes; "unknown" without git).
# The file is rewritten only when its text changes, so that a build without a new commit compiles nothing.
set(commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --short=7 HEAD
                  OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
  if(NOT failed AND head)
    set(commit "${head}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE changes ERROR_QUIET)
    if(changes)
      string(APPEND commit "+")
    endif()
  endif()
endif()
set(text "// Written by cmake/ArapWriteVersion.cmake at build time; do not edit.
#include \"arap/version.h\"

namespace arap {

const char* version() { return \"${VERSION}\"; }
const char* buildCommit() { return \"${commit}\"; }

}  // namespace arap
")
set(previous "")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" previous)
endif()
if(NOT previous STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
