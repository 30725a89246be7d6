# What JSON and selection files say: scenes (constraints and settings), vertex selectors, libigl .dmat and the
# deformation survey's .sel/.def, the report of a deformation, and the surface or volume a deformation works on
# (its reader, solver and writer). nlohmann-json stays private to this part.
add_library(arap_scene OBJECT
  deform_report.cpp
  deformable_mesh.cpp
  scene.cpp
  selection_io.cpp
  vertex_selector.cpp
)
target_include_directories(arap_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arap_scene PUBLIC arap_mesh arap_io arap_solver PRIVATE nlohmann_json::nlohmann_json)
arap_core_part_settings(arap_scene)
