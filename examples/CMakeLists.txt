# The program that regenerates motions/reaching.csv (see its header comment).
add_executable(forcedist_generate_reaching motions/generate_reaching.cpp)
target_link_libraries(forcedist_generate_reaching PRIVATE forcedist_warnings)
set_target_properties(forcedist_generate_reaching PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The program that regenerates a robot motion series from a spec (see its header comment).
add_executable(forcedist_generate_robot_motion motions/generate_robot_motion.cpp)
target_link_libraries(forcedist_generate_robot_motion PRIVATE forcedist_dart_robot yaml-cpp forcedist_warnings)
set_target_properties(forcedist_generate_robot_motion PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The bundled humanoid's reaching motion (45.8 s at 100 Hz, ~8 MB) is a build
# product: regenerated from its spec and the model whenever either changes.
set(FORCEDIST_HUMANOID_MOTION ${PROJECT_BINARY_DIR}/motions/humanoid_reaching.csv)
add_custom_command(OUTPUT ${FORCEDIST_HUMANOID_MOTION}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/motions
  COMMAND forcedist_generate_robot_motion ${CMAKE_CURRENT_SOURCE_DIR}/motions/humanoid_reaching.yaml
          > ${FORCEDIST_HUMANOID_MOTION}
  DEPENDS forcedist_generate_robot_motion motions/humanoid_reaching.yaml models/humanoid/humanoid.urdf
  COMMENT "Generating the humanoid's reaching motion")
add_custom_target(forcedist_motions ALL DEPENDS ${FORCEDIST_HUMANOID_MOTION})

# The example DDS controller (its own process; see its header comment).
add_executable(forcedist_dds_controller dds_controller/controller.cpp)
target_link_libraries(forcedist_dds_controller PRIVATE forcedist_fastdds CLI11::CLI11 forcedist_warnings)
target_compile_definitions(forcedist_dds_controller PRIVATE FORCEDIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(forcedist_dds_controller PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
