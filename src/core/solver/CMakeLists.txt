# The ARAP solver: its options and their table, constraints, weights, rotations, the domain it works on, its state
# (solver_impl.h) with the local step and right-hand side, the iteration loop, L-BFGS, Anderson and the settling
# estimate.
add_library(arap_solver OBJECT
  anderson.cpp
  constraints.cpp
  cotan_weights.cpp
  lbfgs.cpp
  local_step.cpp
  right_hand_side.cpp
  rotations.cpp
  settling_estimate.cpp
  solve_loop.cpp
  solver.cpp
  solver_domain.cpp
  solver_options.cpp
  vertex_order.cpp
)
target_include_directories(arap_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arap_solver PUBLIC arap_mesh arap_sparse arap_parallel)
# The rotation fit has loops that must become vector instructions (see sparse/); -fno-trapping-math lets GCC turn
# its comparisons into selects (nothing relies on floating-point traps; the values computed are the same).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(rotations.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd;-fno-trapping-math")
endif()
arap_core_part_settings(arap_solver)
