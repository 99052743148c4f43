#!/usr/bin/env bash
# Scaling run of the Delaunay benchmark against CGAL.
#
#   bench/run_scaling.sh BUILD/bench/pcl_gamma_bench [OUTDIR]
#
# Generates cube, sphere, cosphere and grid clouds of 1e4, 1e5 and 1e6 points
# (seed 1) into OUTDIR (default /tmp), runs
# `pcl_gamma_bench delaunay FILE --repeat 3 --vs-cgal` on each and prints, for
# each case, a line {"case":KIND,"n":N,"file":FILE} followed by the benchmark's
# JSON lines (pcl_gamma, cgal, ratios). A case that fails prints
# {"case":...,"error":...} and the script goes on; its exit status is then 1.
#
# Environment: KINDS, SIZES, REPEAT, SEED override the defaults below;
# VS_CGAL=0 drops --vs-cgal (for a build without CGAL); BENCH_ARGS adds
# options to every delaunay run (e.g. BENCH_ARGS=--warm-heap).
set -u

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: $0 PATH/TO/pcl_gamma_bench [OUTDIR]" >&2
  exit 2
fi
bench=$1
outdir=${2:-/tmp}
kinds=${KINDS:-"cube sphere cosphere grid"}
sizes=${SIZES:-"10000 100000 1000000"}
repeat=${REPEAT:-3}
seed=${SEED:-1}
cgal_flag=--vs-cgal
[ "${VS_CGAL:-1}" = 0 ] && cgal_flag=

if [ ! -x "$bench" ]; then
  echo "$0: '$bench' is not an executable" >&2
  exit 2
fi
mkdir -p "$outdir" || exit 2

status=0
for kind in $kinds; do
  for n in $sizes; do
    file="$outdir/pcl_gamma_bench_${kind}_${n}_s${seed}.xyz"
    echo "{\"case\":\"$kind\",\"n\":$n,\"file\":\"$file\"}"
    if ! "$bench" gen "$kind" "$n" "$seed" "$file" 2>/dev/null; then
      echo "{\"case\":\"$kind\",\"n\":$n,\"error\":\"gen failed\"}"
      status=1
      continue
    fi
    # shellcheck disable=SC2086  # word splitting of the option lists is wanted
    if ! "$bench" delaunay "$file" --repeat "$repeat" $cgal_flag ${BENCH_ARGS:-}; then
      echo "{\"case\":\"$kind\",\"n\":$n,\"error\":\"delaunay failed\"}"
      status=1
    fi
  done
done
exit $status
