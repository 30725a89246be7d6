# The global step's linear algebra: the backends behind one interface (Eigen's SparseLU and simplicial LDLᵀ, and,
# with libsuitesparse-dev, our supernodal Cholesky on CHOLMOD's analysis with our own triangular sweeps).
add_library(arap_sparse OBJECT
  linear_backend.cpp
)
target_include_directories(arap_sparse PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arap_sparse PUBLIC arap_parallel)
if(ARAP_HAVE_CHOLMOD)
  target_sources(arap_sparse PRIVATE supernodal_cholesky.cpp supernodal_layout.cpp supernodal_sweeps.cpp)
  target_include_directories(arap_sparse SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  # linear_backend.h declares the Cholesky backend only with it, so whoever includes it must see it too.
  target_compile_definitions(arap_sparse PUBLIC ARAP_WITH_CHOLMOD)
  # dlsym: see useOneBlasThread.
  target_link_libraries(arap_sparse PRIVATE ${CHOLMOD_LIBRARY} ${ARAP_LAPACK_LIBRARY} ${ARAP_BLAS_LIBRARY}
                                            ${CMAKE_DL_LIBS})
  # The sweeps' loops must become vector instructions: `#pragma omp simd` is honoured even without the OpenMP
  # runtime (-fopenmp-simd).
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set_source_files_properties(supernodal_sweeps.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd")
  endif()
endif()
arap_core_part_settings(arap_sparse)
