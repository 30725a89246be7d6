# Thread teams: how many threads an iteration runs on (from its own timings, the threads' CPU clocks and
# /proc/stat), the clocks it reads, the size below which a loop stays on one thread, the sums whose bits do not
# depend on the team (fixed_order_sum.h), and the vector clones of the hot loops. OpenMP when the compiler has it.
add_library(arap_parallel OBJECT
  team_clock.cpp
  team_size.cpp
)
target_include_directories(arap_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arap_parallel PUBLIC arap_headers)
if(OpenMP_CXX_FOUND)
  target_link_libraries(arap_parallel PUBLIC OpenMP::OpenMP_CXX)
endif()
arap_core_part_settings(arap_parallel)
