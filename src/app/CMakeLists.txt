# The command line's own parts, GL-free and tested on their own (tests/cli_usage_test.cpp): the help's layout, the
# usage errors with their suggestions, the progress printer.
add_library(arap_cli STATIC
  closest_match.cpp
  help_formatter.cpp
  progress_printer.cpp
  usage_error.cpp
)
target_include_directories(arap_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arap_cli PUBLIC CLI11::CLI11 PRIVATE arap_core)
arap_target_settings(arap_cli)

add_executable(arap
  main.cpp
  man_page.cpp
  deform_command.cpp
  help_command.cpp
)
target_link_libraries(arap PRIVATE arap_cli arap_core CLI11::CLI11 nlohmann_json::nlohmann_json)
arap_target_settings(arap)

if(ARAP_BUILD_VIEWER)
  target_sources(arap PRIVATE view_command.cpp)
  target_link_libraries(arap PRIVATE arap_viewer)
  target_compile_definitions(arap PRIVATE ARAP_WITH_VIEWER)
endif()

# The manual page, written by the program from its own options and keys (arap --man) after each build of it;
# cmake --install puts it in share/man/man1 (cmake/ArapInstall.cmake).
set(ARAP_MAN_PAGE ${CMAKE_CURRENT_BINARY_DIR}/arap.1 CACHE INTERNAL "The manual page arap --man writes")
add_custom_command(OUTPUT ${ARAP_MAN_PAGE} ${ARAP_MAN_PAGE}.gz
  COMMAND ${CMAKE_COMMAND} -DARAP=$<TARGET_FILE:arap> -DOUTPUT=${ARAP_MAN_PAGE}
          -P ${PROJECT_SOURCE_DIR}/cmake/ArapWriteManPage.cmake
  DEPENDS arap ${PROJECT_SOURCE_DIR}/cmake/ArapWriteManPage.cmake
  COMMENT "Writing the manual page arap.1")
add_custom_target(arap_man_page ALL DEPENDS ${ARAP_MAN_PAGE})
