#!/usr/bin/env bash
# Installs forcedist's build and test dependencies from Debian 12 packages.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake pkg-config \
  libeigen3-dev libyaml-cpp-dev libcli11-dev coinor-libipopt-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  libdart-utils-urdf-dev libdart-collision-ode-dev libtinyxml2-dev \
  libfastrtps-dev libfastcdr-dev fastddsgen \
  cyclonedds-dev cyclonedds-tools openssl \
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-cvxopt \
  clang libclang-rt-14-dev >/dev/null
