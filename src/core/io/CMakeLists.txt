# Mesh files: the project's own OFF, OBJ and PLY readers, OpenMesh's STL reader behind a byte-level check, the
# writers of every format, the file layout they share and OBJ materials; the volume (tetrahedral) readers and
# writers of MEDIT, gmsh and TetGen files. OpenMesh stays private to this part.
add_library(arap_io OBJECT
  file_layout.cpp
  fill_volume.cpp
  gmsh_reader.cpp
  material_library.cpp
  medit_reader.cpp
  mesh_io.cpp
  obj_material_files.cpp
  obj_reader.cpp
  obj_writer.cpp
  off_reader.cpp
  off_writer.cpp
  openmesh_precheck.cpp
  openmesh_reader.cpp
  output_path.cpp
  ply_reader.cpp
  ply_writer.cpp
  stl_writer.cpp
  tetgen_reader.cpp
  texture_placement.cpp
  volume_builder.cpp
  volume_io.cpp
  volume_writers.cpp
)
target_include_directories(arap_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arap_io PUBLIC arap_mesh PRIVATE OpenMeshCore)
# OpenMesh's headers use M_PI and friends.
target_compile_definitions(arap_io PRIVATE _USE_MATH_DEFINES)
arap_core_part_settings(arap_io)
