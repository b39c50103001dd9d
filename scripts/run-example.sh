#!/usr/bin/env bash
# Installs the dependencies, builds, and solves the bundled reaching motion with
# the double-support stack (the paper's setting).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2
./build/bin/forcedist solve examples/stacks/double_support.yaml \
  --out build/reaching.jsonl --plot build/reaching.svg
