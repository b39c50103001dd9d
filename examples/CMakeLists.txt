# The program that regenerates motions/reaching.csv (see its header comment).
add_executable(forcedist_generate_reaching motions/generate_reaching.cpp)
target_link_libraries(forcedist_generate_reaching PRIVATE forcedist_warnings)
set_target_properties(forcedist_generate_reaching PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
