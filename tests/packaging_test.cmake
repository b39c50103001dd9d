# Installs forcedist into a scratch prefix, builds examples/plugin against it
# with find_package(forcedist) (only Eigen findable), and lists the plugin with
# the installed CLI.
set(prefix ${BINARY_DIR}/packaging/prefix)
set(plugin_build ${BINARY_DIR}/packaging/plugin)
file(REMOVE_RECURSE ${BINARY_DIR}/packaging)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed: ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix})
# With every dependency but Eigen hidden from find_package: the package must not ask for them.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/plugin -B ${plugin_build} -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_DART=ON -DCMAKE_DISABLE_FIND_PACKAGE_fastrtps=ON)
run(${CMAKE_COMMAND} --build ${plugin_build})
run(${prefix}/bin/forcedist plugins --load ${plugin_build}/libforcedist_shear_penalty.so)
if(NOT last_output MATCHES "shear_penalty")
  message(FATAL_ERROR "the installed forcedist did not list the out-of-tree plugin:\n${last_output}")
endif()
# The installed conformance kit passes the out-of-tree plugin.
run(${prefix}/bin/forcedist conformance --load ${plugin_build}/libforcedist_shear_penalty.so --only shear_penalty)
if(NOT last_output MATCHES "PASS term shear_penalty")
  message(FATAL_ERROR "the out-of-tree plugin did not pass the conformance kit:\n${last_output}")
endif()
message(STATUS "out-of-tree plugin built, loaded and conformant")
