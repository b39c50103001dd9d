# ctest's Fuzz test: builds the libFuzzer targets with Clang in a tree of
# their own (everything instrumented) and runs each for SECONDS on its seed
# corpus (the bundled stacks and broken configs; a few series). A finding
# fails the test and leaves its input in BINARY_DIR/fuzz/findings.
#   cmake -DSOURCE_DIR=… -DBINARY_DIR=… -DCLANG=… -DSECONDS=60 -P run_fuzzers.cmake
set(tree ${BINARY_DIR}/fuzz)
set(findings ${tree}/findings)
file(MAKE_DIRECTORY ${findings} ${tree}/corpus_config ${tree}/corpus_series ${tree}/seeds_series)
execute_process(COMMAND ${CMAKE_COMMAND} -E env CXX=${CLANG}
                        ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${tree}/build -DCMAKE_BUILD_TYPE=RelWithDebInfo
                        -DFORCEDIST_FUZZ=ON -DFORCEDIST_BUILD_TESTS=OFF
                RESULT_VARIABLE configured OUTPUT_QUIET)
if(NOT configured EQUAL 0)
  message(FATAL_ERROR "configuring the fuzz build failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${tree}/build -j2 --target fuzz_stack_config fuzz_series
                RESULT_VARIABLE built OUTPUT_QUIET)
if(NOT built EQUAL 0)
  message(FATAL_ERROR "building the fuzz targets failed")
endif()
# Series seeds: the head of each bundled motion.
file(GLOB motions ${SOURCE_DIR}/examples/motions/*.csv)
foreach(motion ${motions})
  file(STRINGS ${motion} lines LIMIT_COUNT 20)
  list(JOIN lines "\n" head)
  get_filename_component(name ${motion} NAME)
  file(WRITE ${tree}/seeds_series/${name} "${head}\n")
endforeach()
function(fuzz target)
  execute_process(COMMAND ${tree}/build/bin/${target} ${ARGN} -max_total_time=${SECONDS} -max_len=4096 -timeout=10
                          -artifact_prefix=${findings}/${target}-
                  RESULT_VARIABLE result ERROR_VARIABLE log)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${target} found an input that fails (in ${findings}):\n${log}")
  endif()
  string(REGEX MATCH "Done [0-9]+ runs" done "${log}")
  message(STATUS "${target}: ${done} in ${SECONDS} s, no finding")
endfunction()
fuzz(fuzz_stack_config ${tree}/corpus_config ${SOURCE_DIR}/examples/stacks ${SOURCE_DIR}/examples/stacks/humanoid
     ${SOURCE_DIR}/tests/data/broken)
fuzz(fuzz_series ${tree}/corpus_series ${tree}/seeds_series)
