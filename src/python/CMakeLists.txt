# The Python module `arap` (pybind11): built in the CMake build when ARAP_BUILD_PYTHON is on (Debian's python3-dev
# and pybind11-dev), and by `pip install .` (pyproject.toml, scikit-build-core), which installs it with its stubs.
pybind11_add_module(arap_python MODULE arap_module.cpp handle_transform.cpp report_binding.cpp setting_values.cpp)
set_target_properties(arap_python PROPERTIES OUTPUT_NAME arap)
target_link_libraries(arap_python PRIVATE arap_core)
# The stubs beside the built module, as `pip install .` puts them, so that a type checker and an editor find them
# with PYTHONPATH at the build tree (configure_file copies them again whenever they change).
foreach(stub arap.pyi py.typed)
  configure_file(${stub} ${CMAKE_CURRENT_BINARY_DIR}/${stub} COPYONLY)
endforeach()
if(SKBUILD)
  install(TARGETS arap_python LIBRARY DESTINATION .)
  install(FILES arap.pyi py.typed DESTINATION .)
endif()
