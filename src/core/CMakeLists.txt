# The ARAP core: Eigen and OpenMesh only (OpenMesh privately: the public headers need Eigen alone). No GL, windowing or Embree header may be included here
# (tests/core_include_check.cmake enforces it).
add_library(arap_core
  # mesh and its files
  atomic_file.cpp
  file_layout.cpp
  material_library.cpp
  mesh.cpp
  mesh_builder.cpp
  mesh_document.cpp
  mesh_io.cpp
  obj_reader.cpp
  obj_writer.cpp
  off_reader.cpp
  off_writer.cpp
  ply_reader.cpp
  ply_writer.cpp
  stl_writer.cpp
  openmesh_precheck.cpp
  openmesh_reader.cpp
  primitive_meshes.cpp
  text_file.cpp
  # scene and selection files
  scene.cpp
  selection_io.cpp
  # solver
  lbfgs.cpp
  settling_estimate.cpp
  constraints.cpp
  linear_backend.cpp
  cotan_weights.cpp
  rotations.cpp
  solver_options.cpp
  solve_loop.cpp
  solver.cpp
  solver_domain.cpp
  team_size.cpp
  vertex_order.cpp
)
target_include_directories(arap_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arap_core PUBLIC Eigen3::Eigen PRIVATE OpenMeshCore nlohmann_json::nlohmann_json)
# OpenMesh's headers use M_PI and friends.
target_compile_definitions(arap_core PUBLIC _USE_MATH_DEFINES)
# The local step and the right-hand side run in parallel when the compiler has OpenMP; results do not depend on it.
if(TARGET arap_cholmod)
  target_sources(arap_core PRIVATE cholmod_backend.cpp)
  target_link_libraries(arap_core PRIVATE arap_cholmod ${CMAKE_DL_LIBS})  # dlsym: see useOneBlasThread.
endif()
if(OpenMP_CXX_FOUND)
  target_link_libraries(arap_core PRIVATE OpenMP::OpenMP_CXX)
endif()
# The rotation fit and the triangular solves have loops that must become vector instructions: `#pragma omp simd` is
# honoured even without the OpenMP runtime (-fopenmp-simd); -fno-trapping-math lets GCC turn the rotation fit's
# comparisons into selects (nothing relies on floating-point traps; the values computed are the same).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(rotations.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd;-fno-trapping-math")
  set_source_files_properties(cholmod_backend.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd")
endif()
arap_target_settings(arap_core)
