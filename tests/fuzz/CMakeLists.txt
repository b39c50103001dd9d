# libFuzzer targets (FORCEDIST_FUZZ=ON, Clang): the YAML loader and the CSV
# readers on any bytes, under AddressSanitizer and UndefinedBehaviorSanitizer.
# run_fuzzers.cmake builds and runs them from the test suite.
foreach(target fuzz_stack_config fuzz_series)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE forcedist_framework forcedist_contacts forcedist_objectives
                        forcedist_interior_point)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endforeach()
