# Interoperability with another DDS implementation: a Cyclone DDS controller
# (Debian: cyclonedds-dev, cyclonedds-tools) generated from the same IDL with
# its own idlc. Built and tested only where Cyclone DDS is installed.
find_package(CycloneDDS QUIET CONFIG)
find_program(CYCLONE_IDLC idlc)
if(NOT CycloneDDS_FOUND OR NOT CYCLONE_IDLC)
  message(STATUS "Cyclone DDS not found: the DDS interoperability test is not built")
  return()
endif()
enable_language(C)
set(CYCLONE_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/cyclone)
add_custom_command(OUTPUT ${CYCLONE_GENERATED}/forcedist.c ${CYCLONE_GENERATED}/forcedist.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CYCLONE_GENERATED}
  COMMAND ${CMAKE_COMMAND} -E chdir ${CYCLONE_GENERATED} ${CYCLONE_IDLC} -x final ${PROJECT_SOURCE_DIR}/transports/fastdds/forcedist.idl
  DEPENDS ${PROJECT_SOURCE_DIR}/transports/fastdds/forcedist.idl
  COMMENT "Generating the Cyclone DDS types from forcedist.idl")
add_executable(forcedist_cyclone_client cyclone_client.c ${CYCLONE_GENERATED}/forcedist.c)
target_include_directories(forcedist_cyclone_client PRIVATE ${CYCLONE_GENERATED})
target_link_libraries(forcedist_cyclone_client PRIVATE CycloneDDS::ddsc)
