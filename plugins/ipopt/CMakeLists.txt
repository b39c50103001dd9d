# The Ipopt reference solver plugin (Debian: coinor-libipopt-dev).
forcedist_layer_library(forcedist_ipopt ipopt
  SOURCES ipopt_solver.cpp ipopt_program.cpp
  PUBLIC_LINK forcedist_framework
  PRIVATE_LINK PkgConfig::IPOPT)
