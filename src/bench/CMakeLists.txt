# The benchmark harness: our solver timed case by case (arap_bench), and the CGAL peer (arap_bench_cgal, optional
# because its translation unit takes ~40 s to compile). The libigl peer is peers/libigl_arap.py; run.sh runs all.
# Not a test: nothing here is added to CTest.

# What the harness and the CGAL peer share: the case files handed to the peers, peak memory, medians.
add_library(arap_bench_support STATIC
  bench_case.cpp
  case_files.cpp
  peak_memory.cpp
)
target_include_directories(arap_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arap_bench_support PUBLIC arap_core)
arap_target_settings(arap_bench_support)

add_executable(arap_bench arap_bench.cpp bandwidth.cpp file_io.cpp settle.cpp candidates.cpp coarse_mesh.cpp free_block.cpp
                          smooth_shape.cpp)
target_link_libraries(arap_bench PRIVATE arap_bench_support OpenMeshCore OpenMeshTools CLI11::CLI11 nlohmann_json::nlohmann_json)
if(OpenMP_CXX_FOUND)
  target_link_libraries(arap_bench PRIVATE OpenMP::OpenMP_CXX)  # The bandwidth probe reads on every core.
endif()
if(ARAP_HAVE_CHOLMOD)
  # `arap_bench factor`: our numeric factorization against cholmod_factorize, through the backend's own header;
  # and what one factorization of the Hessian costs, for the candidates.
  target_sources(arap_bench PRIVATE factor_compare.cpp hessian_factor.cpp)
  target_include_directories(arap_bench PRIVATE ${PROJECT_SOURCE_DIR}/src/core/sparse)
  target_include_directories(arap_bench SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_compile_definitions(arap_bench PRIVATE ARAP_WITH_CHOLMOD)
  target_link_libraries(arap_bench PRIVATE ${CHOLMOD_LIBRARY} ${CMAKE_DL_LIBS})
endif()
arap_target_settings(arap_bench)

if(ARAP_BUILD_CGAL_PEER)
  # CONFIG: CGAL's find modules would otherwise shadow the plain find_package(OpenMesh/Eigen3) calls.
  find_package(CGAL CONFIG QUIET)
  if(NOT CGAL_FOUND)
    message(FATAL_ERROR "CGAL was not found: install the Debian package libcgal-dev "
                        "(sudo apt-get install libcgal-dev), or configure with -DARAP_BUILD_CGAL_PEER=OFF.")
  endif()
  add_executable(arap_bench_cgal peers/cgal_arap.cpp)
  target_link_libraries(arap_bench_cgal PRIVATE arap_bench_support CGAL::CGAL CLI11::CLI11
                                                nlohmann_json::nlohmann_json)
  # Surface_mesh_deformation's default solver (SparseLU) and closest-rotation traits need Eigen enabled.
  target_compile_definitions(arap_bench_cgal PRIVATE CGAL_EIGEN3_ENABLED)
  arap_target_settings(arap_bench_cgal)

  # The check of the smoothed-rotations energy against CGAL's SRE_ARAP (a test: tests/CMakeLists.txt runs it).
  add_executable(arap_cgal_sre_check peers/cgal_sre_check.cpp)
  target_link_libraries(arap_cgal_sre_check PRIVATE arap_bench_support CGAL::CGAL CLI11::CLI11)
  target_compile_definitions(arap_cgal_sre_check PRIVATE CGAL_EIGEN3_ENABLED)
  arap_target_settings(arap_cgal_sre_check)
endif()
