# Mesh files: the project's own OFF, OBJ and PLY readers, OpenMesh's STL reader behind a byte-level check, the
# writers of every format, the file layout they share and OBJ materials. OpenMesh stays private to this part.
add_library(arap_io OBJECT
  file_layout.cpp
  material_library.cpp
  mesh_io.cpp
  obj_material_files.cpp
  obj_reader.cpp
  obj_writer.cpp
  off_reader.cpp
  off_writer.cpp
  openmesh_precheck.cpp
  openmesh_reader.cpp
  ply_reader.cpp
  ply_writer.cpp
  stl_writer.cpp
  texture_placement.cpp
)
target_include_directories(arap_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arap_io PUBLIC arap_mesh PRIVATE OpenMeshCore)
# OpenMesh's headers use M_PI and friends.
target_compile_definitions(arap_io PRIVATE _USE_MATH_DEFINES)
arap_core_part_settings(arap_io)
