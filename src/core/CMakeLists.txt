# The ARAP core, in parts, each a folder and an object library that links only what it uses, so that a part can
# include only its own headers and those of the parts it links (the public headers in include/arap aside):
#
#   scene     scene and selection files              -> solver, mesh; nlohmann-json privately
#   io        mesh files                             -> mesh; OpenMesh privately
#   solver    the ARAP solver                        -> sparse, parallel, mesh
#   sparse    factorizations and triangular sweeps   -> parallel; CHOLMOD, LAPACK, BLAS privately
#   parallel  thread teams and clocks                -> OpenMP
#   mesh      the mesh and its document              -> Eigen
#
# libarap (arap_core) is all of them in one library. No GL, windowing or Embree header may be included here
# (tests/core_include_check.cmake checks it).

# The public headers, on Eigen alone: what every part and every user of libarap includes.
add_library(arap_headers INTERFACE)
target_include_directories(arap_headers INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(arap_headers INTERFACE Eigen3::Eigen)

# Settings every part shares: position-independent (the Python module links a static libarap), warnings, C++17.
function(arap_core_part_settings part)
  set_target_properties(${part} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  arap_target_settings(${part})
endfunction()

add_subdirectory(mesh)
add_subdirectory(io)
add_subdirectory(parallel)
add_subdirectory(sparse)
add_subdirectory(solver)
add_subdirectory(scene)

set(ARAP_CORE_PARTS arap_mesh arap_io arap_parallel arap_sparse arap_solver arap_scene)
add_library(arap_core)
foreach(part IN LISTS ARAP_CORE_PARTS)
  target_link_libraries(arap_core PRIVATE $<BUILD_INTERFACE:${part}>)
endforeach()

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
# C++17 alone. The parts are build-only targets, so the installed package names what they link privately once more:
# a static libarap's users link these too (see cmake/arapConfig.cmake.in).
set_target_properties(arap_core PROPERTIES EXPORT_NAME arap OUTPUT_NAME arap VERSION ${PROJECT_VERSION}
                                           SOVERSION ${PROJECT_VERSION_MAJOR} POSITION_INDEPENDENT_CODE ON)
target_include_directories(arap_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(arap_core PUBLIC Eigen3::Eigen PRIVATE OpenMeshCore)
if(ARAP_HAVE_CHOLMOD)
  target_link_libraries(arap_core PRIVATE ${CHOLMOD_LIBRARY} ${ARAP_LAPACK_LIBRARY} ${ARAP_BLAS_LIBRARY}
                                          ${CMAKE_DL_LIBS})
endif()
if(OpenMP_CXX_FOUND)
  target_link_libraries(arap_core PRIVATE OpenMP::OpenMP_CXX)
endif()
arap_target_settings(arap_core)

# The parts' link lines are checked when the build links: for each part, a shared library of the part and the parts
# it links, in which no symbol may stay undefined, so that code calling into a part its own does not link fails to
# build (the include folders already keep it from including that part's private headers).
function(arap_part_closure part out)
  set(closure "")
  get_target_property(links ${part} LINK_LIBRARIES)
  foreach(link IN LISTS links)
    if(link IN_LIST ARAP_CORE_PARTS)
      arap_part_closure(${link} below)
      list(APPEND closure ${link} ${below})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES closure)
  set(${out} ${closure} PARENT_SCOPE)
endfunction()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT ARAP_SANITIZE)
  foreach(part IN LISTS ARAP_CORE_PARTS)
    arap_part_closure(${part} closure)
    add_library(${part}_link_check SHARED)
    target_link_libraries(${part}_link_check PRIVATE ${part} ${closure})
    target_link_options(${part}_link_check PRIVATE -Wl,--no-undefined)
  endforeach()
endif()
