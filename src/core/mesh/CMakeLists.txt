# The mesh: positions and triangles, the mesh document (a file's whole contents), the builder the readers fill,
# primitive meshes, the volume document and its boundary triangles, and the text and atomic files every reader and
# writer uses. Eigen only.
add_library(arap_mesh OBJECT
  atomic_file.cpp
  boundary_triangles.cpp
  mesh.cpp
  mesh_builder.cpp
  mesh_document.cpp
  primitive_meshes.cpp
  text_file.cpp
  volume_document.cpp
)
target_include_directories(arap_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arap_mesh PUBLIC arap_headers)
arap_core_part_settings(arap_mesh)
