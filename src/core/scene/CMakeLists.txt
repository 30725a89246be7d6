# What JSON and selection files say: scenes (constraints and settings), vertex selectors, libigl .dmat and the
# deformation survey's .sel/.def, and the report of a deformation. nlohmann-json stays private to this part.
add_library(arap_scene OBJECT
  deform_report.cpp
  scene.cpp
  selection_io.cpp
  vertex_selector.cpp
)
target_include_directories(arap_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arap_scene PUBLIC arap_mesh arap_solver PRIVATE nlohmann_json::nlohmann_json)
arap_core_part_settings(arap_scene)
