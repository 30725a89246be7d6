# Fails when a file breaks the viewer's layering: Embree only in src/pick; GL, GLFW, epoxy, ImGui and stb only in
# src/viewer; and the viewer's GL-free logic, src/viewer/logic (unit-tested without a display), includes none of them.
# Usage: cmake -DROOT=<source dir> -P layering_check.cmake
set(violations "")
function(check_files description regex)
  foreach(file IN LISTS ARGN)
    file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](${regex})")
    if(lines)
      set(violations "${violations}\n  ${file} (${description}): ${lines}" PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

file(GLOB_RECURSE all_sources "${ROOT}/include/*.h" "${ROOT}/src/*.h" "${ROOT}/src/*.cpp")
set(outside_pick ${all_sources})
list(FILTER outside_pick EXCLUDE REGEX "/src/pick/")
check_files("Embree outside src/pick" "embree|rtcore" ${outside_pick})

set(outside_viewer ${all_sources})
list(FILTER outside_viewer EXCLUDE REGEX "/src/viewer/")
check_files("GL, windowing or ImGui outside src/viewer" "GL/|GLFW|epoxy|imgui|backends/|stb_" ${outside_viewer})

file(GLOB_RECURSE logic_files "${ROOT}/src/viewer/logic/*.h" "${ROOT}/src/viewer/logic/*.cpp")
check_files("GL-free viewer logic" "GL/|GLFW|epoxy|imgui|backends/|stb_|embree|rtcore" ${logic_files})

if(violations)
  message(FATAL_ERROR "Layering broken:${violations}")
endif()
list(LENGTH all_sources count)
message(STATUS "${count} source files keep Embree in src/pick and GL, GLFW and ImGui in src/viewer.")
