# The `forcedist` Python module (pybind11): load a stack, set wrenches, poses
# and contact states, solve one instance or a whole series, read numpy arrays.
pybind11_add_module(forcedist_python forcedist_module.cpp)
set_target_properties(forcedist_python PROPERTIES
  OUTPUT_NAME forcedist
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  INSTALL_RPATH "$ORIGIN/../..")
target_link_libraries(forcedist_python PRIVATE forcedist_builtins forcedist_warnings)
# Installed where Debian's interpreter looks for the prefix's modules
# (/usr/local/lib/python3.11/dist-packages for the default prefix).
set(FORCEDIST_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
install(TARGETS forcedist_python LIBRARY DESTINATION ${FORCEDIST_PYTHON_DIR})
