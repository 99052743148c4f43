#!/usr/bin/env bash
# The README's pictures of the methods: the same 4,000 points of a
# candlestick (a wide base, a thin stem and a cup; bench/make_shapes.py,
# seed 1) meshed by the paper's carving (gamma rule), by the cap carving and
# by the default (the inflation, unfolded), rendered by samples/render_ply.py.
# Usage: samples/rule_pictures.sh BUILD_DIR [OUT_DIR (default docs)]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"
out="${2:-$root/docs}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 "$root/bench/make_shapes.py" candlestick 4000 1 "$work" >/dev/null
mkdir -p "$out"
for method in gamma cap inflate; do
  case $method in
  gamma) args=(--no-inflate --rule gamma) ;;
  cap) args=(--no-inflate --rule cap) ;;
  inflate) args=() ;;
  esac
  "$build/samples/pcl_gamma_reconstruct" --quiet "${args[@]}" "$work/candlestick_4000.xyz" \
    "$work/$method.ply"
  python3 "$root/samples/render_ply.py" "$work/$method.ply" "$out/method_$method.png" 0.5
done
