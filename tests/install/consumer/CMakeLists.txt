# A program of someone else's that uses the installed libarap: find_package(arap CONFIG) and arap::arap, nothing
# else. Configured and built by tests/install/install_check.cmake against a fresh `cmake --install` of the build.
cmake_minimum_required(VERSION 3.16)
project(arap_consumer LANGUAGES CXX)

find_package(arap 0.1 CONFIG REQUIRED)

# The usage requirements are Eigen's and C++17: nothing of OpenMesh, GL, GLFW, Embree or ImGui reaches a user.
get_target_property(includes arap::arap INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(links arap::arap INTERFACE_LINK_LIBRARIES)
foreach(item IN LISTS includes links)
  if(item MATCHES "OpenMesh|GL|glfw|embree|imgui|nlohmann" AND NOT item MATCHES "^\\$<LINK_ONLY:")
    message(FATAL_ERROR "arap::arap passes '${item}' on to its users.")
  endif()
endforeach()

add_executable(arap_consumer consumer.cpp)
target_link_libraries(arap_consumer PRIVATE arap::arap)
