# The viewer, in two libraries: arap_viewer_logic is GL-free (camera, picking, selections, drags, interaction state,
# solver thread, embedded shader sources) so it is unit-tested without a display; arap_viewer holds every GL, GLFW and
# ImGui call.

add_subdirectory(logic)
add_subdirectory(render)
