#!/usr/bin/env bash
# The gamma(c) augmentation on inputs that lock at c = 0, for several steps of
# the escalation schedule, and its cost where nothing locks.
#
#   bench/run_augmentation.sh BUILD/bench/pcl_gamma_bench [OUTDIR]
#
# Inputs: test/data/locking/*.xyz (rounded to float, as pcl::PointXYZ reads
# them), the subsets in test/data/locking/shared_subsets.txt when
# ../shared/data exists, and generated bumpy and two-sphere samples of 1e4
# and 1e5 points (seeds 1-3). For each input and each step S in STEPS, one
# line {"input":F,"step":S} followed by the JSON line of
# `pcl_gamma_bench reconstruct F --step S`. For the shared subsets that have a
# ground-truth mesh, also `pcl_gamma_bench distance TRUTH F --step S`.
# Then the controls (test/data/locking/controls, bunny.pcd) with and without
# the augmentation, REPEAT runs each, to show that it costs nothing when
# nothing locks.
set -u
if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: $0 PATH/TO/pcl_gamma_bench [OUTDIR]" >&2
  exit 2
fi
bench=$1
outdir=${2:-/tmp/pcl_gamma_augmentation}
steps=${STEPS:-"0.05 0.1 0.2 0.25 0.5 1"}
repeat=${REPEAT:-5}
here=$(cd "$(dirname "$0")/.." && pwd)
corpus=$here/test/data/locking
shared=$here/../shared/data
mkdir -p "$outdir"

to_float() { # copy of an .xyz with every coordinate rounded to float
  /usr/bin/python3 -c '
import struct, sys
with open(sys.argv[1]) as f, open(sys.argv[2], "w") as g:
    for line in f:
        v = line.split()
        if len(v) >= 3 and not line.lstrip().startswith("#"):
            g.write(" ".join(repr(struct.unpack("f", struct.pack("f", float(x)))[0]) for x in v[:3]) + "\n")
' "$1" "$2"
}

inputs=()
for f in "$corpus"/*.xyz; do
  out=$outdir/$(basename "$f")
  to_float "$f" "$out"
  inputs+=("$out")
done
declare -A truth
if [ -d "$shared" ]; then
  while read -r name seed frac; do
    [ -f "$shared/$name" ] || continue
    out=$outdir/shared_${name%.xyz}_s${seed}_f${frac}.xyz
    /usr/bin/python3 "$corpus/make_corpus.py" --shared-subset "$shared/$name" "$seed" "$frac" "$out.raw" >/dev/null
    to_float "$out.raw" "$out"
    inputs+=("$out")
    mesh=$shared/${name%.xyz}
    case $mesh in *.off|*.obj) truth[$out]=$mesh ;; esac
  done < "$corpus/shared_subsets.txt"
fi
for kind in bumpy twospheres; do
  for n in 10000 100000; do
    for seed in 1 2 3; do
      out=$outdir/${kind}_${n}_${seed}.xyz
      [ -f "$out" ] || "$bench" gen "$kind" "$n" "$seed" "$out" 2>/dev/null
      inputs+=("$out")
    done
  done
done

for f in "${inputs[@]}"; do
  for s in $steps; do
    echo "{\"input\":\"$(basename "$f")\",\"step\":$s}"
    "$bench" reconstruct "$f" --step "$s"
    if [ -n "${truth[$f]:-}" ]; then
      "$bench" distance "${truth[$f]}" "$f" --step "$s" --samples 50000
    fi
  done
done

controls=("$here/test/data/bunny.pcd.xyz")
for f in "$corpus"/controls/*.xyz; do controls+=("$f"); done
out=$outdir/control_sphere_100000.xyz
[ -f "$out" ] || "$bench" gen sphere 100000 1 "$out" 2>/dev/null
controls+=("$out")
for f in "${controls[@]}"; do
  echo "{\"control\":\"$(basename "$f")\",\"augmentation\":\"on\"}"
  "$bench" reconstruct "$f" --repeat "$repeat"
  echo "{\"control\":\"$(basename "$f")\",\"augmentation\":\"off\"}"
  "$bench" reconstruct "$f" --repeat "$repeat" --no-augment
done
