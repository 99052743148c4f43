#!/usr/bin/env bash
# The README's first command: install the packages, build, and run the main
# job on the bundled sample (test/data/bunny.pcd), writing build/bunny_mesh.ply.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPCL_GAMMA_BUILD_TESTS=OFF
cmake --build build -j2 --target pcl_gamma_reconstruct
cd build && ./samples/pcl_gamma_reconstruct
