# Finds every dependency and says which Debian package to install when one is missing.

macro(arap_require_package name debian_package)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "${name} was not found: install the Debian package ${debian_package} "
                        "(sudo apt-get install ${debian_package}, or run .ci/install-deps.sh).")
  endif()
endmacro()

arap_require_package(Eigen3 libeigen3-dev 3.3 NO_MODULE)
# Debian's OpenMesh ships no version file, so no version is asked for.
arap_require_package(OpenMesh libopenmesh-dev CONFIG)
arap_require_package(CLI11 libcli11-dev CONFIG)
arap_require_package(nlohmann_json nlohmann-json3-dev CONFIG)
find_package(Threads REQUIRED)
find_package(OpenMP COMPONENTS CXX)

# CHOLMOD (libsuitesparse-dev) factors the global step several times faster than Eigen's simplicial LDLT when an
# optimized BLAS (libopenblas0-pthread) is the system's BLAS; without it the Cholesky backend uses Eigen's.
# CHOLMOD gives the ordering and the supernodes; the numeric factorization is ours and calls BLAS and LAPACK
# (libblas-dev and liblapack-dev, which libsuitesparse-dev depends on) directly.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(ARAP_BLAS_LIBRARY blas)
find_library(ARAP_LAPACK_LIBRARY lapack)
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY AND ARAP_BLAS_LIBRARY AND ARAP_LAPACK_LIBRARY)
  set(ARAP_HAVE_CHOLMOD ON)  # src/core/sparse uses CHOLMOD_INCLUDE_DIR, CHOLMOD_LIBRARY and the two above privately.
  message(STATUS "Cholesky backend: CHOLMOD (${CHOLMOD_LIBRARY}).")
else()
  message(STATUS "Cholesky backend: Eigen's simplicial LDLT (install libsuitesparse-dev for CHOLMOD).")
endif()

if(ARAP_BUILD_TESTS)
  arap_require_package(GTest libgtest-dev CONFIG)
endif()

if(ARAP_BUILD_PYTHON)
  # Debian's own python3 first (its numpy and pytest come from Debian's packages), unless a caller (pip, through
  # scikit-build-core) names the interpreter.
  if(NOT DEFINED Python3_EXECUTABLE AND NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  arap_require_package(Python3 python3-dev COMPONENTS Interpreter Development.Module)
  arap_require_package(pybind11 pybind11-dev CONFIG)
endif()

if(ARAP_BUILD_VIEWER)
  # A pkg-config module, with the same message as arap_require_package when it is missing.
  macro(arap_require_pkg_config prefix module debian_package)
    pkg_check_modules(${prefix} QUIET IMPORTED_TARGET ${module})
    if(NOT ${prefix}_FOUND)
      message(FATAL_ERROR "${module} was not found by pkg-config: install the Debian package ${debian_package} "
                          "(sudo apt-get install ${debian_package}), or configure with -DARAP_BUILD_VIEWER=OFF.")
    endif()
  endmacro()

  arap_require_package(embree libembree-dev 3)
  arap_require_package(glfw3 libglfw3-dev 3.3)
  arap_require_package(glm libglm-dev)
  arap_require_package(PkgConfig pkg-config)
  arap_require_pkg_config(EPOXY epoxy libepoxy-dev)
  arap_require_pkg_config(IMGUI imgui libimgui-dev)
endif()
