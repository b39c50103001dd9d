# The closed-form Foot CoPs solution of paper §3.5 (no dependencies beyond the framework).
forcedist_layer_library(forcedist_analytic analytic
  SOURCES analytic_solver.cpp
  PUBLIC_LINK forcedist_framework)
