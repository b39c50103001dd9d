# Objective-term plugins. They know only the framework.
add_library(forcedist_objectives SHARED ankle_effort.cpp force_norm.cpp)
add_library(forcedist::objectives ALIAS forcedist_objectives)
set_target_properties(forcedist_objectives PROPERTIES EXPORT_NAME objectives)
target_include_directories(forcedist_objectives PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(forcedist_objectives PUBLIC forcedist_framework PRIVATE $<BUILD_INTERFACE:forcedist_warnings>)
install(TARGETS forcedist_objectives EXPORT forcedistTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/forcedist DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
