#!/usr/bin/env bash
# Configures and builds snowdem (Release) into build/ with two jobs.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${SNOWDEM_CMAKE_ARGS:-}
cmake --build build -j"${SNOWDEM_JOBS:-2}"
