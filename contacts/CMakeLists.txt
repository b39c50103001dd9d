# Contact-model plugins. They know only the framework.
add_library(forcedist_contacts SHARED polygon_contact.cpp point_contact.cpp)
add_library(forcedist::contacts ALIAS forcedist_contacts)
set_target_properties(forcedist_contacts PROPERTIES EXPORT_NAME contacts)
target_include_directories(forcedist_contacts PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(forcedist_contacts PUBLIC forcedist_framework PRIVATE $<BUILD_INTERFACE:forcedist_warnings>)
install(TARGETS forcedist_contacts EXPORT forcedistTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/forcedist DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
