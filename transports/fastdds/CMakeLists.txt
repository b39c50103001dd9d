# The Fast DDS transport (Debian: libfastrtps-dev, fastddsgen). Type support is
# generated from forcedist.idl at build time, never committed.
set(FORCEDIST_IDL_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(FORCEDIST_IDL_SOURCES ${FORCEDIST_IDL_DIR}/forcedist.cxx ${FORCEDIST_IDL_DIR}/forcedistPubSubTypes.cxx)
add_custom_command(OUTPUT ${FORCEDIST_IDL_SOURCES} ${FORCEDIST_IDL_DIR}/forcedist.h ${FORCEDIST_IDL_DIR}/forcedistPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FORCEDIST_IDL_DIR}
  COMMAND ${FASTDDSGEN} -replace -d ${FORCEDIST_IDL_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/forcedist.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/forcedist.idl
  COMMENT "Generating the DDS type support from forcedist.idl")

forcedist_layer_library(forcedist_fastdds fastdds
  SOURCES dds_settings.cpp dds_endpoints.cpp message_conversion.cpp distribution_node.cpp dds_client.cpp ${FORCEDIST_IDL_SOURCES}
  PUBLIC_LINK forcedist_framework fastrtps fastcdr)
target_include_directories(forcedist_fastdds PUBLIC $<BUILD_INTERFACE:${FORCEDIST_IDL_DIR}>)
# The generated code is not ours: no project warnings on it.
set_source_files_properties(${FORCEDIST_IDL_SOURCES} PROPERTIES COMPILE_OPTIONS "-w")
install(FILES ${FORCEDIST_IDL_DIR}/forcedist.h ${FORCEDIST_IDL_DIR}/forcedistPubSubTypes.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
