# The Ipopt reference solver plugin (Debian: coinor-libipopt-dev).
add_library(forcedist_ipopt SHARED ipopt_solver.cpp ipopt_program.cpp)
add_library(forcedist::ipopt ALIAS forcedist_ipopt)
set_target_properties(forcedist_ipopt PROPERTIES EXPORT_NAME ipopt)
target_include_directories(forcedist_ipopt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(forcedist_ipopt PUBLIC forcedist_framework
  PRIVATE PkgConfig::IPOPT $<BUILD_INTERFACE:forcedist_warnings>)
install(TARGETS forcedist_ipopt EXPORT forcedistTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/forcedist DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
