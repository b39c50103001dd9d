# One GoogleTest suite per plugin and per framework part.
include(GoogleTest)

# The example out-of-tree plugin, built here too so the loader tests can use it.
add_library(forcedist_shear_penalty MODULE ${PROJECT_SOURCE_DIR}/examples/plugin/shear_penalty.cpp)
target_link_libraries(forcedist_shear_penalty PRIVATE forcedist_framework)
foreach(kind NO_ENTRY WRONG_ABI THROWS DUPLICATE)
  string(TOLOWER ${kind} name)
  add_library(forcedist_broken_${name} MODULE plugins/broken_plugins.cpp)
  target_compile_definitions(forcedist_broken_${name} PRIVATE BROKEN_${kind})
  target_link_libraries(forcedist_broken_${name} PRIVATE forcedist_framework)
endforeach()

# forcedist_test(name [PROPERTIES ...] [LINKS_FASTDDS]): the properties go to
# every test of it. LINKS_FASTDDS: under AddressSanitizer its processes do not
# check new/delete sizes, which Debian's libfastrtps 2.9 mismatches on every
# reader it deletes (StatisticsReaderImpl, inside the library; ASan cannot
# suppress one library's findings of that kind). (Its security plugins'
# leaks: framework/cli/sanitizer_defaults.cpp.)
function(forcedist_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE forcedist_builtins GTest::gtest_main forcedist_warnings)
  target_compile_definitions(${name} PRIVATE
    FORCEDIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORCEDIST_BINARY_DIR="${PROJECT_BINARY_DIR}"
    FORCEDIST_CLI="$<TARGET_FILE:forcedist>"
    FORCEDIST_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:forcedist_shear_penalty>")
  add_dependencies(${name} forcedist forcedist_shear_penalty forcedist_broken_no_entry
                   forcedist_broken_wrong_abi forcedist_broken_throws forcedist_broken_duplicate)
  cmake_parse_arguments(ARG "LINKS_FASTDDS" "" "PROPERTIES" ${ARGN})
  set(properties ${ARG_PROPERTIES})
  if(FORCEDIST_SANITIZE)
    list(APPEND properties ENVIRONMENT
      "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/ubsan.supp")
    if(ARG_LINKS_FASTDDS)
      list(APPEND properties ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=set:new_delete_type_mismatch=0")
    endif()
  endif()
  if(properties)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

forcedist_test(test_polygon)
forcedist_test(test_wrench_map)
forcedist_test(test_program)
forcedist_test(test_term_hessian)
forcedist_test(test_certificate_search)
forcedist_test(test_contact_switching)
forcedist_test(test_friction_model)
forcedist_test(test_batch)
forcedist_test(test_infeasibility_policy)
forcedist_test(test_objectives)
forcedist_test(test_conformance)
target_link_libraries(test_conformance PRIVATE forcedist_testing)
forcedist_test(test_contacts)
forcedist_test(test_config)
forcedist_test(test_wrench_series)
forcedist_test(test_plugin_loader)
forcedist_test(test_solver_battery)
# Under the sanitizers the margin battery's 660 Ipopt comparisons and Ipopt's 60 infeasible
# problems each outlast ctest's 1500 s: a quarter and a third of them.
if(FORCEDIST_SANITIZE)
  target_compile_definitions(test_solver_battery PRIVATE FORCEDIST_MARGIN_BATTERY_TRIALS=165
                                                         FORCEDIST_REFERENCE_INFEASIBLE_PROBLEMS=20)
endif()
forcedist_test(test_near_boundary_battery)
# Under the sanitizers (~10x slower) the battery's default is 10^4 problems.
if(FORCEDIST_SANITIZE)
  target_compile_definitions(test_near_boundary_battery PRIVATE FORCEDIST_BATTERY_DEFAULT_PROBLEMS=10000)
endif()
forcedist_test(test_interior_point)
target_include_directories(test_interior_point PRIVATE ${PROJECT_SOURCE_DIR}/plugins/interior_point)
forcedist_test(test_block_kkt)
forcedist_test(test_active_set_polish)
target_include_directories(test_block_kkt PRIVATE ${PROJECT_SOURCE_DIR}/plugins/interior_point)
forcedist_test(test_cop_margin_motion)
forcedist_test(test_unique_optimum)
# Under the sanitizers a quarter of the motion against Ipopt on the margins outlasts 1500 s.
if(FORCEDIST_SANITIZE)
  target_compile_definitions(test_unique_optimum PRIVATE FORCEDIST_UNIQUE_MARGIN_STRIDE=20)
endif()
forcedist_test(test_surface)
forcedist_test(test_analytic)
forcedist_test(test_cli)
forcedist_test(test_robot)
target_link_libraries(test_robot PRIVATE forcedist_dart_robot dart)
forcedist_test(test_robot_stack)
target_link_libraries(test_robot_stack PRIVATE yaml-cpp)
add_dependencies(test_robot_stack forcedist_motions)
forcedist_test(test_simulation)
forcedist_test(test_robot_realtime)
add_dependencies(test_robot_realtime forcedist_motions)
forcedist_test(test_dds LINKS_FASTDDS)
target_link_libraries(test_dds PRIVATE yaml-cpp)  # the broken-request corpus
target_include_directories(test_dds PRIVATE ${PROJECT_SOURCE_DIR}/transports/fastdds)  # a controller's endpoints made one by one
add_dependencies(test_dds forcedist_dds_controller)
forcedist_test(test_dds_realtime LINKS_FASTDDS)
forcedist_test(test_dds_throughput LINKS_FASTDDS PROPERTIES RUN_SERIAL TRUE)
add_dependencies(test_dds_throughput forcedist_dds_controller)
add_subdirectory(interop)
if(TARGET forcedist_cyclone_client)
  target_compile_definitions(test_dds PRIVATE FORCEDIST_CYCLONE_CLIENT="$<TARGET_FILE:forcedist_cyclone_client>")
  add_dependencies(test_dds forcedist_cyclone_client)
endif()

# Fuzzing: the YAML loader and the CSV readers under libFuzzer for 60 s each,
# built with Clang in a tree of their own (tests/fuzz), when Clang and its
# fuzzer runtime are installed (scripts/install-deps.sh installs them).
find_program(FORCEDIST_CLANGXX NAMES clang++ clang++-14)
file(GLOB libfuzzer /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a)
if(FORCEDIST_CLANGXX AND libfuzzer)
  add_test(NAME Fuzz.ConfigAndSeriesFor60sEach
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
            -DCLANG=${FORCEDIST_CLANGXX} -DSECONDS=60 -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzers.cmake)
  set_tests_properties(Fuzz.ConfigAndSeriesFor60sEach PROPERTIES TIMEOUT 1500)
endif()

# Packaging: install to a scratch prefix, then build examples/plugin out of tree.
add_test(NAME packaging_out_of_tree_plugin
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging_test.cmake)
set_tests_properties(packaging_out_of_tree_plugin PROPERTIES TIMEOUT 600)

# The benchmark program (docs/performance.md); built, not run by ctest.
add_executable(forcedist_bench bench/forcedist_bench.cpp)
target_link_libraries(forcedist_bench PRIVATE forcedist_builtins forcedist_warnings)
target_compile_definitions(forcedist_bench PRIVATE FORCEDIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(forcedist_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The per-tick benchmark of a robot stack (docs/performance.md); built, not run by ctest.
add_executable(forcedist_robot_tick_bench bench/robot_tick_bench.cpp)
target_link_libraries(forcedist_robot_tick_bench PRIVATE forcedist_builtins forcedist_warnings)
target_compile_definitions(forcedist_robot_tick_bench PRIVATE
  FORCEDIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FORCEDIST_BINARY_DIR="${PROJECT_BINARY_DIR}")
set_target_properties(forcedist_robot_tick_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# What the DDS node adds to a round trip against raw Fast DDS ping-pong (docs/performance.md); built, not run by ctest.
add_executable(forcedist_dds_roundtrip_bench bench/dds_roundtrip_bench.cpp)
target_link_libraries(forcedist_dds_roundtrip_bench PRIVATE forcedist_builtins forcedist_warnings)
target_include_directories(forcedist_dds_roundtrip_bench PRIVATE ${PROJECT_SOURCE_DIR}/transports/fastdds)
target_compile_definitions(forcedist_dds_roundtrip_bench PRIVATE
  FORCEDIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FORCEDIST_CLI="$<TARGET_FILE:forcedist>")
set_target_properties(forcedist_dds_roundtrip_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The Python bindings' pytest suite, through Debian's interpreter (the one they are built for).
add_test(NAME Python.Bindings COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(Python.Bindings PROPERTIES ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FORCEDIST_SOURCE_DIR=${PROJECT_SOURCE_DIR};FORCEDIST_CLI=$<TARGET_FILE:forcedist>")
# Under the sanitizers the interpreter must load their runtimes before the
# module, and the interpreter's own never-freed objects are not this project's leaks.
if(FORCEDIST_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set_tests_properties(Python.Bindings PROPERTIES ENVIRONMENT_MODIFICATION
    "LD_PRELOAD=set:${asan_runtime} ${ubsan_runtime};ASAN_OPTIONS=set:detect_leaks=0")
endif()
