# libFuzzer targets for the file readers: a standalone project, built with clang by .ci/fuzz.sh, so that the main
# build (g++) never needs clang. It compiles the reader sources of the core's parts itself, with the fuzzer's
# coverage instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer; the solver sources are not needed.
#
#   CXX=clang++ cmake -S tests/fuzz -B build-fuzz -G Ninja && cmake --build build-fuzz
#   build-fuzz/off_fuzzer tests/fuzz/corpus/off_fuzzer      (see .ci/fuzz.sh for the CI settings)
cmake_minimum_required(VERSION 3.16)
project(arap_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "The fuzz targets need clang's libFuzzer: configure with CXX=clang++ "
                      "(sudo apt-get install clang libclang-rt-14-dev, or run .ci/fuzz.sh).")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Optimized, with line numbers in sanitizer reports." FORCE)
endif()

get_filename_component(ARAP_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
list(APPEND CMAKE_MODULE_PATH "${ARAP_ROOT}/cmake")
include(ArapWarnings)

find_package(Eigen3 3.3 NO_MODULE QUIET)
find_package(OpenMesh CONFIG QUIET)
find_package(nlohmann_json CONFIG QUIET)
foreach(dependency IN ITEMS "Eigen3;libeigen3-dev" "OpenMesh;libopenmesh-dev" "nlohmann_json;nlohmann-json3-dev")
  list(GET dependency 0 name)
  list(GET dependency 1 debian_package)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "${name} was not found: install the Debian package ${debian_package} "
                        "(sudo apt-get install ${debian_package}, or run .ci/install-deps.sh).")
  endif()
endforeach()

set(ARAP_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The readers and what they call: mesh files (OFF, OBJ, and OpenMesh for PLY/STL, which readMesh links), volume
# mesh files (MEDIT, gmsh, TetGen), the scene, the .sel/.def/.dmat files, the vertex selectors and the constraints
# they build (a cube to resolve them on).
# Instrumented for coverage (fuzzer-no-link).
add_library(arap_fuzz_core STATIC
  ${ARAP_ROOT}/src/core/io/file_layout.cpp
  ${ARAP_ROOT}/src/core/io/gmsh_reader.cpp
  ${ARAP_ROOT}/src/core/io/material_library.cpp
  ${ARAP_ROOT}/src/core/io/medit_reader.cpp
  ${ARAP_ROOT}/src/core/io/mesh_io.cpp
  ${ARAP_ROOT}/src/core/io/obj_material_files.cpp
  ${ARAP_ROOT}/src/core/io/obj_reader.cpp
  ${ARAP_ROOT}/src/core/io/obj_writer.cpp
  ${ARAP_ROOT}/src/core/io/off_reader.cpp
  ${ARAP_ROOT}/src/core/io/off_writer.cpp
  ${ARAP_ROOT}/src/core/io/openmesh_precheck.cpp
  ${ARAP_ROOT}/src/core/io/openmesh_reader.cpp
  ${ARAP_ROOT}/src/core/io/output_path.cpp
  ${ARAP_ROOT}/src/core/io/ply_reader.cpp
  ${ARAP_ROOT}/src/core/io/ply_writer.cpp
  ${ARAP_ROOT}/src/core/io/stl_writer.cpp
  ${ARAP_ROOT}/src/core/io/tetgen_reader.cpp
  ${ARAP_ROOT}/src/core/io/texture_placement.cpp
  ${ARAP_ROOT}/src/core/io/volume_builder.cpp
  ${ARAP_ROOT}/src/core/io/volume_io.cpp
  ${ARAP_ROOT}/src/core/io/volume_writers.cpp
  ${ARAP_ROOT}/src/core/mesh/atomic_file.cpp
  ${ARAP_ROOT}/src/core/mesh/boundary_triangles.cpp
  ${ARAP_ROOT}/src/core/mesh/mesh.cpp
  ${ARAP_ROOT}/src/core/mesh/mesh_builder.cpp
  ${ARAP_ROOT}/src/core/mesh/mesh_document.cpp
  ${ARAP_ROOT}/src/core/mesh/primitive_meshes.cpp
  ${ARAP_ROOT}/src/core/mesh/text_file.cpp
  ${ARAP_ROOT}/src/core/mesh/volume_document.cpp
  ${ARAP_ROOT}/src/core/scene/scene.cpp
  ${ARAP_ROOT}/src/core/scene/selection_io.cpp
  ${ARAP_ROOT}/src/core/scene/vertex_selector.cpp
  ${ARAP_ROOT}/src/core/solver/constraints.cpp
  ${ARAP_ROOT}/src/core/solver/solver_options.cpp
)
target_include_directories(arap_fuzz_core PUBLIC ${ARAP_ROOT}/include
  ${ARAP_ROOT}/src/core/mesh ${ARAP_ROOT}/src/core/io ${ARAP_ROOT}/src/core/scene ${ARAP_ROOT}/src/core/solver)
target_link_libraries(arap_fuzz_core PUBLIC Eigen3::Eigen OpenMeshCore PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(arap_fuzz_core PUBLIC _USE_MATH_DEFINES)
target_compile_options(arap_fuzz_core PUBLIC ${ARAP_FUZZ_SANITIZERS} PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(arap_fuzz_core PUBLIC -fsanitize=address,undefined)
arap_target_settings(arap_fuzz_core)

# One executable per reader; libFuzzer provides main().
function(arap_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE arap_fuzz_core)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  arap_target_settings(${name})
endfunction()

arap_add_fuzzer(off_fuzzer mesh_fuzzer.cpp)
target_compile_definitions(off_fuzzer PRIVATE ARAP_FUZZ_EXTENSION=".off")
arap_add_fuzzer(obj_fuzzer mesh_fuzzer.cpp)
target_compile_definitions(obj_fuzzer PRIVATE ARAP_FUZZ_EXTENSION=".obj")
arap_add_fuzzer(ply_fuzzer mesh_fuzzer.cpp)
target_compile_definitions(ply_fuzzer PRIVATE ARAP_FUZZ_EXTENSION=".ply")
arap_add_fuzzer(stl_fuzzer mesh_fuzzer.cpp)
target_compile_definitions(stl_fuzzer PRIVATE ARAP_FUZZ_EXTENSION=".stl")
arap_add_fuzzer(medit_fuzzer volume_fuzzer.cpp)
target_compile_definitions(medit_fuzzer PRIVATE ARAP_FUZZ_EXTENSION=".mesh")
arap_add_fuzzer(gmsh_fuzzer volume_fuzzer.cpp)
target_compile_definitions(gmsh_fuzzer PRIVATE ARAP_FUZZ_EXTENSION=".msh")
# TetGen: the input is NODE \0 ELE [\0 FACE] (volume_fuzzer.cpp).
arap_add_fuzzer(tetgen_fuzzer volume_fuzzer.cpp)
target_compile_definitions(tetgen_fuzzer PRIVATE ARAP_FUZZ_EXTENSION=".node")
arap_add_fuzzer(scene_fuzzer scene_fuzzer.cpp)
arap_add_fuzzer(survey_fuzzer survey_fuzzer.cpp)
arap_add_fuzzer(dmat_fuzzer dmat_fuzzer.cpp)
