# Picking: the only library that includes Embree; its users see include/arap/pick/picker.h alone.
add_library(arap_pick STATIC
  picker.cpp
)
target_link_libraries(arap_pick PUBLIC arap_core PRIVATE embree)
arap_target_settings(arap_pick)
