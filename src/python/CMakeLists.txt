# The Python module `arap` (pybind11): built in the CMake build when ARAP_BUILD_PYTHON is on (Debian's python3-dev
# and pybind11-dev), and by `pip install .` (pyproject.toml, scikit-build-core), which installs it with its stubs.
pybind11_add_module(arap_python MODULE arap_module.cpp)
set_target_properties(arap_python PROPERTIES OUTPUT_NAME arap)
target_link_libraries(arap_python PRIVATE arap_core)
if(SKBUILD)
  install(TARGETS arap_python LIBRARY DESTINATION .)
  install(FILES arap.pyi py.typed DESTINATION .)
endif()
