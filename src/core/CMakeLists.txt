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
  team_clock.cpp
  team_size.cpp
  vertex_order.cpp
)
# version.cpp: arap::version() and arap::buildCommit(), rewritten at build time when the commit changes.
set(ARAP_VERSION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(arap_version
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ARAP_VERSION_SOURCE} -DVERSION=${PROJECT_VERSION}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/ArapWriteVersion.cmake
  BYPRODUCTS ${ARAP_VERSION_SOURCE}
  VERBATIM)
target_sources(arap_core PRIVATE ${ARAP_VERSION_SOURCE})
add_dependencies(arap_core arap_version)

# Installed as libarap (static or shared: BUILD_SHARED_LIBS) and exported as arap::arap, whose users need Eigen and
# C++17 alone; OpenMesh, nlohmann-json, CHOLMOD and OpenMP stay private (a static libarap links them: see
# cmake/arapConfig.cmake.in). Position-independent either way, so that the Python module can link the static one.
set_target_properties(arap_core PROPERTIES EXPORT_NAME arap OUTPUT_NAME arap VERSION ${PROJECT_VERSION}
                                           SOVERSION ${PROJECT_VERSION_MAJOR} POSITION_INDEPENDENT_CODE ON)
target_include_directories(arap_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(arap_core PUBLIC Eigen3::Eigen PRIVATE OpenMeshCore $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# OpenMesh's headers use M_PI and friends.
target_compile_definitions(arap_core PRIVATE _USE_MATH_DEFINES)
# The local step and the right-hand side run in parallel when the compiler has OpenMP; results do not depend on it.
if(ARAP_HAVE_CHOLMOD)
  target_sources(arap_core PRIVATE cholmod_backend.cpp supernodal_cholesky.cpp supernodal_layout.cpp)
  target_include_directories(arap_core SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_compile_definitions(arap_core PRIVATE ARAP_WITH_CHOLMOD)
  # dlsym: see useOneBlasThread.
  target_link_libraries(arap_core PRIVATE ${CHOLMOD_LIBRARY} ${ARAP_LAPACK_LIBRARY} ${ARAP_BLAS_LIBRARY} ${CMAKE_DL_LIBS})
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
