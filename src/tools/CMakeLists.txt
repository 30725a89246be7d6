# Generates the demo meshes and scenes committed in data/.
add_executable(arap_make_demo_meshes make_demo_meshes.cpp)
target_link_libraries(arap_make_demo_meshes PRIVATE arap_core)
arap_target_settings(arap_make_demo_meshes)
