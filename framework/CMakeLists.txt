# The framework: core types, assembly, registries, config, I/O. Knows no plugin.
forcedist_layer_library(forcedist_framework framework
  SOURCES
    src/contact_model.cpp
    src/friction_model.cpp
    src/activity_series.cpp
    src/batch.cpp
    src/conic_export.cpp
    src/contact_switching.cpp
    src/derivative_check.cpp
    src/certificates.cpp
    src/certificate_search.cpp
    src/objective_term.cpp
    src/params.cpp
    src/plugin_loader.cpp
    src/active_set_guess.cpp
    src/active_set_polish.cpp
    src/polish.cpp
    src/polygon.cpp
    src/term_hessian.cpp
    src/pose.cpp
    src/program.cpp
    src/registry.cpp
    src/robot.cpp
    src/robot_binding.cpp
    src/robot_series.cpp
    src/series_reader.cpp
    src/series_run.cpp
    src/series_summary.cpp
    src/solution.cpp
    src/solution_writer.cpp
    src/solver.cpp
    src/stack.cpp
    src/timing_stats.cpp
    src/wrench_series.cpp
  PUBLIC_LINK Eigen3::Eigen
  PRIVATE_LINK yaml-cpp ${CMAKE_DL_LIBS})
