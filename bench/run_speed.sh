#!/usr/bin/env bash
# The speed bench (issue 15): whole programs against their peers, each in its
# own process as a user runs it, alternating, on this machine.
#
#   bench/run_speed.sh BUILD OUTDIR
#
# BUILD is a Release build directory with bench/pcl_gamma_bench (built with
# CGAL) and samples/pcl_gamma_reconstruct. It
# 1. generates the clouds with `pcl_gamma_bench gen` (seed 1) into OUTDIR;
# 2. times the Delaunay build against CGAL's Delaunay_triangulation_3
#    (`pcl_gamma_bench delaunay FILE --repeat 3 --vs-cgal`) on cube, sphere
#    and bumpy clouds of 10^6 points (KINDS, DELAUNAY_N), then both on every
#    hardware thread (`--threads`, CGAL's parallel build; needs TBB);
# 3. runs the whole pipeline, `pcl_gamma_reconstruct FILE OUT.ply --stats`
#    with --threads 1 and with every hardware thread, against CGAL's
#    advancing front as a program (`pcl_gamma_bench afsr FILE OUT.ply`),
#    under /usr/bin/time -v (wall clock, peak resident memory), REPEAT
#    (default 3) times each in turn, on the bumpy sphere at each size of
#    SIZES; AFSR only up to AFSR_MAX points;
# 4. writes every measurement as a JSON line to OUTDIR/speed.jsonl, then
#    bench/speed_report.py makes OUTDIR/speed.md (the tables, medians) and
#    OUTDIR/speed.png (time against N, log-log).
#
# Environment: SIZES (default "100000 300000 1000000 3000000 10000000"),
# REPEAT, REPEAT_LARGE (runs above 10^6 points, default 1), AFSR_MAX
# (default 1000000), DELAUNAY_N, KINDS, PYTHON.
set -u
if [ $# -ne 2 ]; then
  echo "usage: $0 BUILD OUTDIR" >&2
  exit 2
fi
build=$1
out=$2
bench="$build/bench/pcl_gamma_bench"
program="$build/samples/pcl_gamma_reconstruct"
sizes=${SIZES:-"100000 300000 1000000 3000000 10000000"}
repeat=${REPEAT:-3}
repeat_large=${REPEAT_LARGE:-1}
afsr_max=${AFSR_MAX:-1000000}
delaunay_n=${DELAUNAY_N:-1000000}
kinds=${KINDS:-"cube sphere bumpy"}
python=${PYTHON:-python3}
here="$(cd "$(dirname "$0")" && pwd)"
for x in "$bench" "$program" /usr/bin/time; do
  if [ ! -x "$x" ]; then
    echo "$0: '$x' is not an executable" >&2
    exit 2
  fi
done
mkdir -p "$out" || exit 2
log="$out/speed.jsonl"
: >"$log"
status=0

cloud() { # KIND N -> path (generated once)
  local f="$out/${1}_${2}.xyz"
  [ -s "$f" ] || "$bench" gen "$1" "$2" 1 "$f" >/dev/null 2>&1 || return 1
  echo "$f"
}

# One timed process: TOOL N RUN command...; appends one JSON line.
timed() {
  local tool=$1 n=$2 run=$3
  shift 3
  local t="$out/time.txt" o="$out/stdout.txt"
  if ! /usr/bin/time -v "$@" >"$o" 2>"$t"; then
    echo "{\"tool\":\"$tool\",\"n\":$n,\"run\":$run,\"error\":\"exit status\"}" >>"$log"
    status=1
    return
  fi
  local wall rss
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, p, ":"); s = 0;
         for (i = 1; i <= n; ++i) s = s * 60 + p[i]; print s}' "$t")
  rss=$(awk -F': ' '/Maximum resident set size/ {print $2 * 1024}' "$t")
  local extra=""
  [ -s "$out/stats.json" ] && [ "${tool#pcl_gamma}" != "$tool" ] &&
    extra=",\"stats\":$(cat "$out/stats.json")"
  echo "{\"tool\":\"$tool\",\"n\":$n,\"run\":$run,\"wall\":$wall,\"peak_rss\":$rss$extra}" >>"$log"
  rm -f "$out/stats.json"
}

echo "== Delaunay against CGAL, $delaunay_n points"
for kind in $kinds; do
  f=$(cloud "$kind" "$delaunay_n") || { status=1; continue; }
  "$bench" delaunay "$f" --repeat 3 --vs-cgal 2>/dev/null |
    sed "s/^{/{\"case\":\"$kind\",\"n\":$delaunay_n,\"delaunay\":true,/" >>"$log" || status=1
done

threads_all=$(nproc)
if [ "$threads_all" -gt 1 ]; then
  echo "== Delaunay on $threads_all threads against CGAL's parallel build, $delaunay_n points"
  for kind in $kinds; do
    f=$(cloud "$kind" "$delaunay_n") || { status=1; continue; }
    "$bench" delaunay "$f" --repeat 3 --vs-cgal --threads "$threads_all" 2>/dev/null |
      sed "s/^{/{\"case\":\"$kind, $threads_all threads\",\"n\":$delaunay_n,\"delaunay\":true,/" \
        >>"$log" || status=1
  done
fi

for n in $sizes; do
  echo "== pipeline, bumpy sphere, $n points"
  f=$(cloud bumpy "$n") || { status=1; continue; }
  runs=$repeat
  [ "$n" -gt 1000000 ] && runs=$repeat_large
  for run in $(seq 1 "$runs"); do
    timed "pcl_gamma_1" "$n" "$run" "$program" --quiet --threads 1 --stats "$out/stats.json" \
      "$f" "$out/mesh.ply"
    timed "pcl_gamma_$threads_all" "$n" "$run" "$program" --quiet --threads 0 \
      --stats "$out/stats.json" "$f" "$out/mesh.ply"
    if [ "$n" -le "$afsr_max" ]; then
      timed "afsr" "$n" "$run" "$bench" afsr "$f" "$out/mesh_afsr.ply"
    fi
  done
  rm -f "$out/mesh.ply" "$out/mesh_afsr.ply"
done

"$python" "$here/speed_report.py" "$log" "$out/speed.md" "$out/speed.png" || status=1
exit $status
