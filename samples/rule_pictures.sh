#!/usr/bin/env bash
# The README's pictures of the selection rules: the same 4,000 points of a
# dumbbell (two spheres and a neck; bench/make_shapes.py, seed 1) meshed with
# the paper's rule and with the default, rendered by samples/render_ply.py.
# Usage: samples/rule_pictures.sh BUILD_DIR [OUT_DIR (default docs)]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"
out="${2:-$root/docs}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 "$root/bench/make_shapes.py" dumbbell 4000 1 "$work" >/dev/null
mkdir -p "$out"
for rule in gamma cap; do
  "$build/samples/pcl_gamma_reconstruct" --quiet --rule "$rule" "$work/dumbbell_4000.xyz" \
    "$work/$rule.ply"
  python3 "$root/samples/render_ply.py" "$work/$rule.ply" "$out/rules_$rule.png" 0.9
done
