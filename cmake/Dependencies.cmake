# Every dependency comes from a Debian package; a missing one names the package.
macro(forcedist_require found package what)
  if(NOT ${found})
    message(FATAL_ERROR "forcedist needs ${what}: install it with 'apt-get install ${package}'")
  endif()
endmacro()

find_package(Eigen3 3.4 QUIET NO_MODULE)
forcedist_require(Eigen3_FOUND libeigen3-dev "Eigen 3.4")

find_package(yaml-cpp QUIET)
forcedist_require(yaml-cpp_FOUND libyaml-cpp-dev "yaml-cpp")

find_package(CLI11 QUIET)
forcedist_require(CLI11_FOUND libcli11-dev "CLI11")

find_package(PkgConfig QUIET)
forcedist_require(PKG_CONFIG_FOUND pkg-config "pkg-config")
pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
forcedist_require(IPOPT_FOUND coinor-libipopt-dev "Ipopt")

find_package(DART 6.12 QUIET CONFIG COMPONENTS utils-urdf collision-ode)
forcedist_require(DART_FOUND "libdart-utils-urdf-dev libdart-collision-ode-dev" "DART 6.12")
pkg_check_modules(TINYXML2 QUIET IMPORTED_TARGET tinyxml2)
forcedist_require(TINYXML2_FOUND libtinyxml2-dev "tinyxml2")

find_package(fastcdr QUIET)
find_package(fastrtps 2.9 QUIET)
forcedist_require(fastrtps_FOUND libfastrtps-dev "Fast DDS 2.9")
find_program(FASTDDSGEN fastddsgen)
forcedist_require(FASTDDSGEN fastddsgen "fastddsgen (the IDL code generator)")

# Debian's interpreter, whose packages (python3-numpy) the module is used with,
# ahead of any other python3 on the PATH (pyenv, a virtualenv).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 QUIET COMPONENTS Interpreter Development)
forcedist_require(Python3_FOUND python3-dev "Python 3 with its headers")
find_package(pybind11 2.10 QUIET CONFIG)
forcedist_require(pybind11_FOUND pybind11-dev "pybind11")
# Python modules are checked by importing them with the interpreter the module is built for.
macro(forcedist_require_python_modules imports package what)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import ${imports}" RESULT_VARIABLE forcedist_import_failed
                  OUTPUT_QUIET ERROR_QUIET)
  if(forcedist_import_failed)
    message(FATAL_ERROR "forcedist needs ${what}: install it with 'apt-get install ${package}'")
  endif()
endmacro()
# The module hands out numpy arrays: NumPy must import (it has no build-time part here).
forcedist_require_python_modules(numpy python3-numpy "NumPy")

if(FORCEDIST_BUILD_TESTS)
  # The Python suite runs under pytest; its example plots with matplotlib.
  forcedist_require_python_modules("pytest, matplotlib" "python3-pytest python3-matplotlib" "pytest and matplotlib (the Python tests)")
  find_package(GTest QUIET)
  forcedist_require(GTest_FOUND libgtest-dev "GoogleTest")
  find_package(benchmark QUIET)
  forcedist_require(benchmark_FOUND libbenchmark-dev "Google Benchmark")
endif()

# A shared library of one layer, installed and exported as forcedist::<export_name>.
# Usage: forcedist_layer_library(<target> <export_name> SOURCES … [PUBLIC_LINK …] [PRIVATE_LINK …])
function(forcedist_layer_library target export_name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  add_library(${target} SHARED ${ARG_SOURCES})
  add_library(forcedist::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_LINK}
    PRIVATE ${ARG_PRIVATE_LINK} $<BUILD_INTERFACE:forcedist_warnings>)
  install(TARGETS ${target} EXPORT forcedistTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/forcedist DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
