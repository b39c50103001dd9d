# The framework: core types, assembly, registries, config, I/O. Knows no plugin.
add_library(forcedist_framework SHARED
  src/contact_model.cpp
  src/derivative_check.cpp
  src/kkt.cpp
  src/objective_term.cpp
  src/params.cpp
  src/plugin_loader.cpp
  src/polish.cpp
  src/polygon.cpp
  src/pose.cpp
  src/program.cpp
  src/registry.cpp
  src/solution.cpp
  src/solution_writer.cpp
  src/solver.cpp
  src/stack.cpp
  src/timing_stats.cpp
  src/wrench_series.cpp)
add_library(forcedist::framework ALIAS forcedist_framework)
set_target_properties(forcedist_framework PROPERTIES OUTPUT_NAME forcedist_framework EXPORT_NAME framework)
target_include_directories(forcedist_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(forcedist_framework
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:forcedist_warnings>)

install(TARGETS forcedist_framework EXPORT forcedistTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/forcedist DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
