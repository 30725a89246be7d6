cmake_minimum_required(VERSION 3.16)
project(arap VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release by default)." FORCE)
endif()

option(ARAP_BUILD_VIEWER "Build the interactive viewer (needs GLFW, GLM, Embree, ImGui, libepoxy)." ON)
option(ARAP_BUILD_TESTS "Build the GoogleTest suite." ON)
option(ARAP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer." OFF)
option(ARAP_BUILD_BENCH "Build the benchmark harness." ON)
option(ARAP_BUILD_PYTHON "Build the Python module arap (needs python3-dev and pybind11-dev)." ON)
option(ARAP_BUILD_CGAL_PEER "Build the CGAL peer of the benchmark (slow to compile; needs libcgal-dev)." OFF)

option(BUILD_SHARED_LIBS "Build libarap as a shared library (static by default)." OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(ArapDependencies)
include(ArapWarnings)

add_subdirectory(src)
if(NOT SKBUILD)  # pip install . installs the Python module alone (src/python).
  include(ArapInstall)
endif()

if(ARAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
