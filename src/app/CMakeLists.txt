add_executable(arap
  main.cpp
  deform_command.cpp
)
target_link_libraries(arap PRIVATE arap_core CLI11::CLI11 nlohmann_json::nlohmann_json)
arap_target_settings(arap)

if(ARAP_BUILD_VIEWER)
  target_sources(arap PRIVATE view_command.cpp)
  target_link_libraries(arap PRIVATE arap_viewer)
  target_compile_definitions(arap PRIVATE ARAP_WITH_VIEWER)
endif()
