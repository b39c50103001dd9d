cmake_minimum_required(VERSION 3.16)
project(forcedist VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FORCEDIST_BUILD_TESTS "Build the GoogleTest suites and benchmarks" ON)
option(FORCEDIST_WERROR "Treat the project's warnings as errors (CI builds with it)" OFF)
option(FORCEDIST_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FORCEDIST_FUZZ "Build the libFuzzer targets (tests/fuzz; needs Clang): everything instrumented for them" OFF)
if(FORCEDIST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FORCEDIST_FUZZ needs Clang (CXX=clang++): libFuzzer is Clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(FORCEDIST_SANITIZE)
  # Undefined behaviour stops a test (halt_on_error in the tests' UBSAN_OPTIONS)
  # unless tests/sanitizers/ubsan.supp lists it as a third-party header's.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Eigen stops trusting malloc's alignment under AddressSanitizer and frees
  # through its own header, while DART and Ipopt, built without it, hand over
  # plain malloc blocks: keep one convention (glibc's malloc is 16-byte aligned).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)

# One warning set for every target of the project (generated code and
# third-party headers, included as system headers, are not ours).
add_library(forcedist_warnings INTERFACE)
target_compile_options(forcedist_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       $<$<BOOL:${FORCEDIST_WERROR}>:-Werror>)

add_subdirectory(framework)
add_subdirectory(contacts)
add_subdirectory(objectives)
add_subdirectory(plugins)
add_subdirectory(transports/fastdds)
add_subdirectory(framework/testing)
add_subdirectory(framework/cli)
add_subdirectory(framework/python)
add_subdirectory(examples)

if(FORCEDIST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FORCEDIST_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Installed CMake package: find_package(forcedist) in an out-of-tree project.
include(CMakePackageConfigHelpers)
install(EXPORT forcedistTargets NAMESPACE forcedist::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/forcedist)
configure_package_config_file(cmake/forcedistConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/forcedistConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/forcedist)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/forcedistConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/forcedistConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/forcedistConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/forcedist)
