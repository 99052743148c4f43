#!/usr/bin/env bash
# The fidelity bench (issue 10): reconstruct()'s inflation (the default), every
# selection rule's carving alone, and CGAL's advancing front on the same
# points, against the exact truth.
#
#   bench/run_fidelity.sh BUILD/bench/pcl_gamma_bench OUTDIR
#
# 1. Generates candlestick, dumbbell and bumpy samples of 10^4 points
#    (area-uniform and --uneven, seed 1), the held-out plate and spiky (10^4,
#    area-uniform), twist, gear and dimpled (10^4, both samplings) and bumpy
#    10^5 (area-uniform) with bench/make_shapes.py.
# 2. Runs `pcl_gamma_bench compare POINTS TRUTH --out-dir OUTDIR` on each and
#    on the closed models of SHARED (default /work/shared/data) that exist:
#    bunny.off, spot.obj, fandisk.off, cheburashka.off, elephant.off and the
#    held-out sphere.off, with
#    the .xyz copies next to them as the points. JSON lines go to
#    OUTDIR/fidelity.jsonl, meshes to OUTDIR/<set>_<method>.ply. Each set is
#    run a second time with --refine --no-afsr (REFINE=0: not), meshes
#    <set>_<method>_refine.ply (not rendered).
# 3. Renders OUTDIR/<set>_<method>.png with samples/render_ply.py for every
#    mesh of at most MAX_RENDER (40000) triangles, two at a time, and copies
#    those of the synthetic area-uniform 10^4 sets to bench/fidelity/ (the
#    shared models' licences keep renders of them out of the repository).
# 4. Writes bench/RESULTS_FIDELITY.md from the JSON.
#
# Environment: SHARED, SAMPLES (compare --samples, default 200000),
# COMPARE_ARGS (more compare options), REFINE, BUMPY_100K=0 (skip the 10^5
# sample), MAX_RENDER, PYTHON (default python3).
set -u
if [ $# -ne 2 ]; then
  echo "usage: $0 PATH/TO/pcl_gamma_bench OUTDIR" >&2
  exit 2
fi
bench=$1
outdir=$2
here=$(cd "$(dirname "$0")" && pwd) # bench/
shared=${SHARED:-/work/shared/data}
samples=${SAMPLES:-200000}
compare_args=${COMPARE_ARGS:-}
refine=${REFINE:-1}
max_render=${MAX_RENDER:-40000}
python=${PYTHON:-python3}
mkdir -p "$outdir"
jsonl=$outdir/fidelity.jsonl
: >"$jsonl"
t_start=$(date +%s)
started=$(date -u '+%Y-%m-%d %H:%M UTC')

# 1. Synthetic shapes with exact truth.
sets=() # "POINTS TRUTH" pairs
# add_shape SHAPE N [--uneven]: make the sample and its truth, add the pair.
add_shape() {
  local stem
  stem=$("$python" "$here/make_shapes.py" "$1" "$2" 1 "$outdir" "${@:3}") || exit 1
  sets+=("$stem.xyz $stem.off")
}
for shape in candlestick dumbbell bumpy; do
  add_shape "$shape" 10000
  add_shape "$shape" 10000 --uneven
done
# Held out: shapes added after the methods were tuned on the others (plate,
# spiky), and after the unfolding flips were (twist, gear, dimpled, also
# uneven).
add_shape plate 10000
add_shape spiky 10000
for shape in twist gear dimpled; do
  add_shape "$shape" 10000
  add_shape "$shape" 10000 --uneven
done
if [ "${BUMPY_100K:-1}" != 0 ]; then
  add_shape bumpy 100000
fi
# The closed models of the shared data (elephant is genus 3).
for model in bunny.off spot.obj fandisk.off cheburashka.off elephant.off sphere.off; do
  if [ -f "$shared/$model" ] && [ -f "$shared/$model.xyz" ]; then
    sets+=("$shared/$model.xyz $shared/$model")
  else
    echo "run_fidelity: $shared/$model not found, skipped" >&2
  fi
done

# 2. compare, one set at a time (the timings are of one process alone).
for s in "${sets[@]}"; do
  read -r points truth <<<"$s"
  echo "run_fidelity: compare $points" >&2
  # shellcheck disable=SC2086
  "$bench" compare "$points" "$truth" --samples "$samples" --out-dir "$outdir" \
    $compare_args >>"$jsonl" || echo "run_fidelity: compare failed on $points" >&2
  if [ "$refine" != 0 ]; then
    # shellcheck disable=SC2086
    "$bench" compare "$points" "$truth" --samples "$samples" --out-dir "$outdir" --refine \
      --rules gamma,cap,scaled_cap --no-afsr $compare_args >>"$jsonl" || echo "run_fidelity: compare --refine failed on $points" >&2
  fi
done
t_compare=$(date +%s)

# 3. Pictures of every mesh up to max_render triangles.
"$python" - "$jsonl" "$max_render" >"$outdir/render_list.txt" <<'EOF'
import json, sys
for line in open(sys.argv[1]):
    d = json.loads(line)
    if 'mesh' in d and not d.get('refine') and d['triangles'] <= int(sys.argv[2]):
        print(d['mesh'])
EOF
# shellcheck disable=SC2016
xargs -P 2 -I{} sh -c 'png=${1%.ply}.png; '"$python"' "$2" "$1" "$png" >/dev/null || echo "run_fidelity: render failed: $1" >&2' \
  _ {} "$here/../samples/render_ply.py" <"$outdir/render_list.txt"
t_render=$(date +%s)

pngs=()
while read -r mesh; do
  [ -f "${mesh%.ply}.png" ] && pngs+=("${mesh%.ply}.png")
done <"$outdir/render_list.txt"
total_bytes=0
for p in "${pngs[@]}"; do
  total_bytes=$((total_bytes + $(stat -c %s "$p")))
done
# Only our own synthetic shapes are kept in the repository: the shared
# models' licences (shared/data/README.md) keep them, and so renders of
# them, out of it; their pictures stay in OUTDIR.
keep=()
png_rule="the synthetic 10^4 area-uniform sets only (the shared models stay out of the repository)"
for p in "${pngs[@]}"; do
  case "$(basename "$p")" in
  *_uneven_*) ;;
  candlestick_10000_* | dumbbell_10000_* | bumpy_10000_* | plate_10000_* | spiky_10000_* | \
    twist_10000_* | gear_10000_* | dimpled_10000_*) keep+=("$p") ;;
  esac
done
mkdir -p "$here/fidelity"
rm -f "$here"/fidelity/*.png
for p in "${keep[@]}"; do
  cp "$p" "$here/fidelity/"
done
echo "run_fidelity: ${#pngs[@]} PNGs ($total_bytes bytes), ${#keep[@]} kept in bench/fidelity" >&2

# 4. The report.
t_end=$(date +%s)
commit=$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)
# The library as built: uncommitted changes outside bench/ would change it.
dirty=$(cd "$here/.." && git status --porcelain -- . ':!bench' 2>/dev/null | grep -q . &&
  echo " with uncommitted changes outside bench/")
cpu=$(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | sed 's/.*: //')
cores=$(nproc 2>/dev/null || echo '?')
FID_STARTED=$started FID_COMMIT="$commit$dirty" FID_CPU=$cpu FID_CORES=$cores \
  FID_COMPARE=$((t_compare - t_start)) FID_RENDER=$((t_render - t_compare)) \
  FID_TOTAL=$((t_end - t_start)) FID_SAMPLES=$samples FID_ARGS=$compare_args \
  FID_PNGS="${#pngs[@]} PNGs rendered ($total_bytes bytes), ${#keep[@]} kept in bench/fidelity ($png_rule)" \
  "$python" - "$jsonl" "$here/RESULTS_FIDELITY.md" "$here/fidelity" "$max_render" <<'EOF'
import json, os, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
out, picdir, max_render = sys.argv[2], sys.argv[3], int(sys.argv[4])
e = os.environ
meta = dict(started=e['FID_STARTED'], commit=e['FID_COMMIT'], cpu=e['FID_CPU'],
            cores=e['FID_CORES'], compare=int(e['FID_COMPARE']), render=int(e['FID_RENDER']),
            total=int(e['FID_TOTAL']), samples=e['FID_SAMPLES'], args=e['FID_ARGS'].strip(),
            pngs=e['FID_PNGS'])
order = ['inflate', 'grown', 'gamma', 'cap', 'scaled_cap', 'gamma+refine', 'cap+refine', 'scaled_cap+refine', 'afsr']
sets = []
for r in rows:
    if r['set'] not in sets:
        sets.append(r['set'])
    r['label'] = r['method'] + ('+refine' if r.get('refine') and r['method'] != 'afsr' else '')
by = {(r['set'], r['label']): r for r in rows}
notes = {'elephant': ' (genus 3: no genus-0 mesh such as a Hamilton polyhedron can match it; '
                     'the validator also rejects a perfect genus-3 mesh, by its Euler characteristic)',
         'bunny': '', 'spot': '', 'fandisk': '', 'cheburashka': '',
         'plate_10000': ' (held out: added after the tuning)',
         'spiky_10000': ' (held out: added after the tuning)',
         'twist_10000': ' (held out: added after the unfolding was tuned)',
         'twist_10000_uneven': ' (held out: added after the unfolding was tuned)',
         'gear_10000': ' (held out: added after the unfolding was tuned)',
         'gear_10000_uneven': ' (held out: added after the unfolding was tuned)',
         'dimpled_10000': ' (held out: added after the unfolding was tuned)',
         'dimpled_10000_uneven': ' (held out: added after the unfolding was tuned)',
         'sphere': ' (held out: 162 points on one sphere, all co-spherical)'}

def yn(b):
    return 'yes' if b else 'no'

def num(x, digits=4):
    if x is None:
        return '-'
    return '%.*g' % (digits, x)

def ratio(a, b):
    if a is None or b is None or b == 0:
        return '-'
    x = a / b
    return '%.0f' % x if x >= 100 else '%.3g' % x

L = []
L.append('# Fidelity bench: the inflation and the selection rules against CGAL\'s advancing front')
L.append('')
L.append('Produced by `bench/run_fidelity.sh build-bench/bench/pcl_gamma_bench OUTDIR` '
         '(which runs `pcl_gamma_bench compare POINTS TRUTH --samples %s --out-dir OUTDIR%s` '
         'on each set) on %s, commit %s, Release build, on %s with %s cores; CGAL %s. '
         'Wall time: %d s of `compare`, %d s of rendering, %d s in all. Raw output: the '
         'script\'s `OUTDIR/fidelity.jsonl` (one line per set and method). See '
         '`bench/README.md` for what each field means.'
         % (meta['samples'], (' ' + meta['args']) if meta['args'] else '', meta['started'],
            meta['commit'], meta['cpu'], meta['cores'],
            next((r['cgal'] for r in rows if 'cgal' in r), 'not built in'),
            meta['compare'], meta['render'], meta['total']))
L.append('')
L.append('Methods: `inflate` is `pcl_gamma::reconstruct()` with its default options: the '
         'Delaunay cells labelled inside/outside and the inside grown as a ball until every '
         'point is on it, its surface then unfolded by edge flips that lower the bending, '
         'or, where the growth falls short ("(carved)" after "complete / '
         'Hamilton"), the cap carving; `grown` is the same without the unfolding flips; `gamma`, `cap`, `scaled_cap` are the carving from the '
         'hull alone (`inflate = false`) with that `SelectionRule` and otherwise default '
         'options (c = 0, the '
         'gamma(c) augmentation where the carving locks; "(c = -x)" after "complete / '
         'Hamilton" is the c it needed); `afsr` is '
         '`CGAL::advancing_front_surface_reconstruction` with its default parameters; CGAL '
         'orients each component of its facets consistently, but on some inputs inwards, and '
         '`compare` turns over every component whose signed volume is negative (here on %d '
         'of %d sets, field `reoriented`), so that the validator and the pictures judge the '
         'surface and not the orientation. '
         'Distances are relative to the truth\'s bounding-box diagonal (sampled, %s '
         'points per mesh); "large faces" are faces over 10x the median face area; '
         '"complete" is the library\'s status for ours and, for AFSR, a closed 2-manifold '
         'through every point; "Hamilton" is the test suite\'s validator '
         '(`test/hamilton_validator.cpp`). Seconds: the reconstruction call alone, one run. '
         'Meshes above %d triangles are not rendered; %s.'
         % (sum(1 for r in rows if r.get('reoriented', 0) > 0),
            sum(1 for r in rows if r['method'] == 'afsr'), meta['samples'], max_render,
            meta['pngs']))
L.append('')
L.append('## Ratio ours / AFSR of the mean distances')
L.append('')
L.append('Each cell: mean mesh→truth ratio / mean truth→mesh ratio; below 1 is closer to the '
         'truth than AFSR. `inflate` is the library\'s default; the rules are the carving '
         'alone (the default\'s fallback is cap+refine); `+refine`: with '
         '`ReconstructionOptions::refine` (`compare --refine`), the default after a carving '
         '(the columns without it have it off).')
L.append('')
summary = ['inflate', 'grown', 'cap', 'cap+refine', 'gamma', 'gamma+refine', 'scaled_cap', 'scaled_cap+refine']
summary = [m for m in summary if any((s, m) in by for s in sets)]
held_out = ('plate_10000', 'spiky_10000', 'sphere', 'twist_10000', 'twist_10000_uneven',
            'gear_10000', 'gear_10000_uneven', 'dimpled_10000', 'dimpled_10000_uneven')
L.append('| set | ' + ' | '.join(summary) + ' |')
L.append('|---|' + '---:|' * len(summary))
for s in sets:
    a = by.get((s, 'afsr'))
    cells = []
    for m in summary:
        r = by.get((s, m))
        cells.append('%s / %s' % tuple(ratio(r[k], a[k]) for k in
                                       ['mean_mesh_to_truth', 'mean_truth_to_mesh'])
                     if r and a else '-')
    name = s + (' (genus 3)' if s == 'elephant' else '') + (
        ' (held out)' if s in held_out else '')
    L.append('| %s | %s |' % (name, ' | '.join(cells)))
L.append('')
for s in sets:
    first = next(r for r in rows if r['set'] == s)
    L.append('## %s%s' % (s, notes.get(s, '')))
    L.append('')
    L.append('%d points (%d distinct), truth `%s`.' % (first['points'], first['distinct_points'],
                                                      os.path.basename(first['truth'])))
    L.append('')
    L.append('| method | complete / Hamilton | triangles | border edges | components | '
             'points missed | mean m→t | mean t→m | Hausdorff | large faces | seconds |')
    L.append('|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|')
    whys = []
    for m in order:
        r = by.get((s, m))
        if not r:
            continue
        ch = '%s / %s' % (yn(r['complete']), yn(r['hamilton']))
        if m != 'afsr' and r.get('status') == 'locked':
            ch += ' (locked, %d inside)' % r['inside']
        if m in ('inflate', 'grown') and not r.get('inflated', True):
            ch += ' (carved)'
        if m != 'afsr' and r.get('c_used', 0) < 0:
            ch += ' (c = %g)' % r['c_used']
        if r['nonmanifold_edges']:
            ch += ', %d non-manifold edges' % r['nonmanifold_edges']
        if r['nonmanifold_vertices']:
            ch += ', %d non-manifold vertices' % r['nonmanifold_vertices']
        L.append('| %s | %s | %d | %d | %d | %d | %s | %s | %s | %d | %s |' % (
            m, ch, r['triangles'], r['border_edges'], r['components'], r['points_missed'],
            num(r['mean_mesh_to_truth']), num(r['mean_truth_to_mesh']), num(r['hausdorff']),
            r['large_faces'], num(r['seconds'], 3)))
        if not r['hamilton']:
            whys.append('%s: %s (Euler characteristic %d%s)' % (
                m, r.get('why', ''), r['euler'],
                ', %d misoriented edges' % r['misoriented_edges'] if r['misoriented_edges'] else ''))
        if r.get('reoriented', 0) > 0:
            whys.append('%s: %d component(s) turned outwards' % (m, r['reoriented']))
    L.append('')
    if whys:
        L.append('Notes (why not Hamilton, reorientation): ' + '; '.join(whys) + '.')
        L.append('')
    pics = [m for m in order if os.path.exists(os.path.join(picdir, '%s_%s.png' % (s, m)))]
    # (the +refine meshes are not rendered)
    if pics:
        L.append(' '.join('![%s %s](fidelity/%s_%s.png)' % (s, m, s, m) for m in pics))
        L.append('')
        L.append('Pictures, left to right: ' + ', '.join(pics) + ' (samples/render_ply.py; red: '
                 'visible back faces).')
        L.append('')
    elif any(by[(s, m)]['triangles'] > max_render for m in order if (s, m) in by):
        L.append('No pictures: meshes above %d triangles are not rendered.' % max_render)
        L.append('')
    else:
        L.append('No pictures kept for this set: bench/fidelity keeps the synthetic area-uniform '
                 'sets only (the shared models\' licences keep them out of the repository); '
                 'run bench/run_fidelity.sh to see them.')
        L.append('')
open(out, 'w').write('\n'.join(L))
EOF
echo "run_fidelity: wrote $jsonl and $here/RESULTS_FIDELITY.md in $((t_end - t_start)) s" >&2
