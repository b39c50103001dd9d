# Every dependency comes from a Debian package; a missing one names the package.
macro(forcedist_require found package what)
  if(NOT ${found})
    message(FATAL_ERROR "forcedist needs ${what}: install it with 'apt-get install ${package}'")
  endif()
endmacro()

find_package(Eigen3 3.4 QUIET NO_MODULE)
forcedist_require(Eigen3_FOUND libeigen3-dev "Eigen 3.4")

find_package(yaml-cpp QUIET)
forcedist_require(yaml-cpp_FOUND libyaml-cpp-dev "yaml-cpp")

find_package(CLI11 QUIET)
forcedist_require(CLI11_FOUND libcli11-dev "CLI11")

find_package(PkgConfig QUIET)
forcedist_require(PKG_CONFIG_FOUND pkg-config "pkg-config")
pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
forcedist_require(IPOPT_FOUND coinor-libipopt-dev "Ipopt")

if(FORCEDIST_BUILD_TESTS)
  find_package(GTest QUIET)
  forcedist_require(GTest_FOUND libgtest-dev "GoogleTest")
  find_package(benchmark QUIET)
  forcedist_require(benchmark_FOUND libbenchmark-dev "Google Benchmark")
endif()
