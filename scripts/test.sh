#!/usr/bin/env bash
# The README's second command: build everything with warnings as errors and
# run the whole test suite. Extended tests read ../shared/data when it exists
# and skip cleanly when it does not.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPCL_GAMMA_WERROR=ON -DPCL_GAMMA_BUILD_TESTS=ON
cmake --build build -j2
ctest --test-dir build --output-on-failure --timeout 900
