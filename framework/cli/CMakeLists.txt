# The `forcedist` executable: the one place that links every built-in plugin.
add_library(forcedist_builtins STATIC builtins.cpp)
target_include_directories(forcedist_builtins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(forcedist_builtins PUBLIC forcedist_contacts forcedist_objectives forcedist_ipopt forcedist_interior_point forcedist_analytic forcedist_dart_robot forcedist_dart_simulation forcedist_fastdds
  PRIVATE forcedist_warnings)

add_executable(forcedist main.cpp compare.cpp conformance.cpp cop_plot.cpp export.cpp series_input.cpp simulate.cpp serve.cpp solve_many.cpp)
if(FORCEDIST_SANITIZE)
  target_sources(forcedist PRIVATE sanitizer_defaults.cpp)
endif()
target_link_libraries(forcedist PRIVATE forcedist_builtins forcedist_testing CLI11::CLI11 forcedist_warnings)
set_target_properties(forcedist PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS forcedist RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
