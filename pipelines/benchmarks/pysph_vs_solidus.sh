#!/usr/bin/env bash
# PySPH (Debian's python3-pysph, WCSPH scheme) and solidus-sph side by side on the same 3D dam
# break: the same particles (PySPH reads solidus-sph's initial snapshot), Wendland C2 kernel,
# h/dp, CFL number, sound speed and artificial viscosity of the case file, one force evaluation
# per step (solidus-sph's Verlet, PySPH's PEC), a fixed number of steps, on 1 and 2 OpenMP
# threads, each run repeated. Writes <out>/runs.csv (one row per run) and <out>/table.md (best
# of the repeats, both throughputs and their ratio) for docs/performance.md, "PySPH comparison".
#
#   pipelines/benchmarks/pysph_vs_solidus.sh                       # defaults below
#   pipelines/benchmarks/pysph_vs_solidus.sh --sizes "0.005:100" --threads 2 --repeats 1
#   pipelines/benchmarks/pysph_vs_solidus.sh --pysph-only          # no solidus-sph needed
#
# The scene is a solidus-sph case file (its --dp replaced by each size): by default
# cases/dam-break/dam-break-3d.ini, a water column a x a x 2a (x, y, z), a = 0.1 m, in an open
# tank 4a x a x 2a, c0 = 20 m/s; with --config builtin the same geometry, built here, and
# c0 = 10 sqrt(2 g a). Walls: ceil(2h/dp) = 3 layers of dynamic boundary
# particles; gravity -9.80665 m/s^2 along z; hydrostatic initial density. Options:
#   --config FILE|builtin   the scene [default cases/dam-break/dam-break-3d.ini; copied to <out>]
#   --sizes "DP:STEPS ..."  particle spacings [m] and timed steps [default "0.005:100 0.0027:25"]
#   --threads "T ..."       OpenMP thread counts [default "1 2"]
#   --repeats N             runs per code, size and thread count; the table keeps the best [3]
#   --out DIR               output folder [default runs/benchmarks/pysph-vs-solidus]
#   --solidus-sph EXE       [default build/tools/solidus-sph/solidus-sph]
#   --pysph-only            run PySPH alone on its own copy of the scene (same lattice rules)
# Needs /usr/bin/python3 with python3-pysph and python3-scipy (Debian), h5py for the scene:
# `pipelines/setup-debian.sh --benchmarks` installs them.
set -euo pipefail

top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
sizes="0.005:100 0.0027:25"
config="$top/cases/dam-break/dam-break-3d.ini"
threads="1 2"
repeats=3
out="$top/runs/benchmarks/pysph-vs-solidus"
solidus_sph="$top/build/tools/solidus-sph/solidus-sph"
pysph_only=0
python=/usr/bin/python3   # Debian's interpreter: python3-pysph is installed for it
# The Python side (the scene's settings, PySPH's run, the CSV rows, the table) is the studies'
# package: `"$python" -m solidus_studies.<module>`.
export PYTHONPATH="$top/pipelines${PYTHONPATH:+:$PYTHONPATH}"

while [ $# -gt 0 ]; do
  case "$1" in
    --config) config="$2"; shift 2 ;;
    --sizes) sizes="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --repeats) repeats="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --solidus-sph) solidus_sph="$2"; shift 2 ;;
    --pysph-only) pysph_only=1; shift ;;
    -h|--help) sed -n '2,26p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "pysph_vs_solidus.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if ! "$python" -c 'import pysph, scipy' 2>/dev/null; then
  echo "pysph_vs_solidus.sh: $python cannot import pysph and scipy: apt-get install python3-pysph python3-scipy" >&2
  exit 2
fi
if [ "$pysph_only" = 0 ] && [ ! -x "$solidus_sph" ]; then
  echo "pysph_vs_solidus.sh: --solidus-sph '$solidus_sph' is not an executable (build it, or give --pysph-only)" >&2
  exit 2
fi
if ! [[ "$repeats" =~ ^[1-9][0-9]*$ ]]; then
  echo "pysph_vs_solidus.sh: --repeats '$repeats': expected a positive integer" >&2
  exit 2
fi

# The scene, shared by both codes: a case file's settings, or the built-in scene's.
g=9.80665
if [ "$config" = builtin ]; then
  a=0.1
  c0=$("$python" -c "import math; print(repr(10 * math.sqrt(2 * $g * $a)))")
  alpha=0.1 cfl=0.2 hdx=1.3 rho0=1000.0
  tank_length=$("$python" -c "print(repr(4 * $a))")
  tank_height=$("$python" -c "print(repr(2 * $a))")
  scene_is_column_in_tank=1
else
  [ -f "$config" ] || { echo "pysph_vs_solidus.sh: --config '$config': no such file" >&2; exit 2; }
  # Both codes read one frozen copy, so an edit of the case during the runs changes neither.
  mkdir -p "$out"
  cp "$config" "$out/scene.ini"
  config="$out/scene.ini"
  settings=$("$python" -m solidus_studies.benchmark_case_scene "$config") || exit 2
  eval "$settings"
  if [ "$pysph_only" = 1 ] && [ "$scene_is_column_in_tank" != 1 ]; then
    echo "pysph_vs_solidus.sh: --pysph-only builds one column at the origin of a tank as deep; $config describes another scene" >&2
    exit 2
  fi
fi
a2=$("$python" -c "print(repr(2 * $a))")

mkdir -p "$out"
csv="$out/runs.csv"
tmp_csv="$csv.tmp"
echo "code,scene,threads,repeat,n_fluid,n_boundary,steps,force_evaluations_per_step,wall_s,cpu_s,mean_neighbours_fluid,mean_neighbours_all,pairs_per_force_evaluation,load_1min" > "$tmp_csv"

load() { cut -d' ' -f1 /proc/loadavg; }

# Sets solidus_args to solidus-sph's options for the scene. Args: dp threads max_steps output.h5
solidus_scene_args() {
  if [ "$config" = builtin ]; then
    solidus_args=(--dimension 3 --h-factor "$hdx"
      --fluid-block "0 0 0 $a $a $a2" --boundary-tank "0 0 0 $tank_length $a $tank_height"
      --sound-speed "$c0" --gravity "0 0 -$g" --alpha "$alpha" --beta 0 --rho-ref "$rho0")
  else
    solidus_args=(--config "$config")
  fi
  # The command line wins over the case file: the size, the run's length, no snapshots but the
  # first and the last, and the settings the comparison fixes.
  solidus_args+=(--dp "$1" --kernel wendland --integrator verlet --cfl "$cfl"
    --max-steps "$3" --end-time 1e9 --snapshot-interval 0 --snapshot-every 0
    --series-every 1000000 --threads "$2" --output "$4")
}

# One solidus-sph run; appends its CSV row. Args: dp steps threads repeat output.h5
# Wall time: the tool's own figure (time stepping only). CPU time: the process's user + system
# time for the run less that of a 1-step run (start-up, scene, snapshots and step 1 cancel),
# over steps - 1 steps.
run_solidus() {
  local dp=$1 steps=$2 t=$3 r=$4 h5=$5 log="${5%.h5}.log" l cpu_n cpu_1 solidus_args
  local TIMEFORMAT='%U %S'
  l=$(load)
  solidus_scene_args "$dp" "$t" "$steps" "$h5"
  { time "$solidus_sph" "${solidus_args[@]}" > "$log" 2>&1 ; } 2> "$log.cpu" \
    || { echo "solidus-sph failed, see $log" >&2; tail -5 "$log" >&2; exit 1; }
  solidus_scene_args "$dp" "$t" 1 "${h5%.h5}-1step.h5"
  { time "$solidus_sph" "${solidus_args[@]}" > "$log.1step" 2>&1 ; } 2> "$log.1step.cpu" \
    || { echo "solidus-sph failed, see $log.1step" >&2; tail -5 "$log.1step" >&2; exit 1; }
  rm -f "${h5%.h5}-1step.h5" "${h5%.h5}-1step.h5.xmf"
  cpu_n=$(awk '{print $1 + $2}' "$log.cpu")
  cpu_1=$(awk '{print $1 + $2}' "$log.1step.cpu")
  # Its closing line: "<n> steps to t = <t> s in <wall> s: <p> particle-steps/s, <q> pairs/s, <m> neighbours"
  "$python" -m solidus_studies.benchmark_solidus_row --log "$log" --checkpoint "$h5" --scene "$scene" \
    --threads "$t" --repeat "$r" --load "$l" --cpu-s "$cpu_n" --cpu-1step-s "$cpu_1" >> "$tmp_csv"
}

# One PySPH run; appends its CSV row. Args: dp steps threads repeat [checkpoint]
run_pysph() {
  local dp=$1 steps=$2 t=$3 r=$4 from=${5:-} json l
  json="$out/$scene/pysph-t$t-r$r.json"
  l=$(load)
  local args=(--openmp --dp "$dp" --a "$a" --tank-length "$tank_length"
              --tank-height "$tank_height" --hdx "$hdx" --courant "$cfl" --c0 "$c0"
              --alpha "$alpha" --rho0 "$rho0" --steps "$steps" --integrator pec
              --disable-output -q
              -d "$out/$scene/pysph-output" --result-json "$json")
  [ -n "$from" ] && args+=(--from-checkpoint "$from")
  OMP_NUM_THREADS=$t "$python" -m solidus_studies.benchmark_pysph_dam_break "${args[@]}" \
    > "${json%.json}.log" 2>&1 || { echo "PySPH failed, see ${json%.json}.log" >&2; tail -5 "${json%.json}.log" >&2; exit 1; }
  "$python" - "$json" "$scene" "$r" "$l" >> "$tmp_csv" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
print(','.join(str(v) for v in [
    'pysph', sys.argv[2], r['threads'], sys.argv[3], r['n_fluid'], r['n_boundary'],
    r['steps_timed'], r['force_evaluations_per_step'], repr(r['wall_s']), repr(r['cpu_s']),
    repr(r['mean_neighbours_fluid']), repr(r['mean_neighbours_all']),
    repr(r['pairs_per_force_evaluation']), sys.argv[4]]))
EOF
}

for size in $sizes; do
  dp=${size%%:*}
  steps=${size##*:}
  scene="dp$dp"
  mkdir -p "$out/$scene"
  scene_h5=""
  for r in $(seq 1 "$repeats"); do
    for t in $threads; do
      if [ "$pysph_only" = 0 ]; then
        h5="$out/$scene/solidus-t$t-r$r.h5"
        run_solidus "$dp" "$steps" "$t" "$r" "$h5"
        # The first run's initial snapshot is the scene PySPH runs; later outputs go.
        if [ -z "$scene_h5" ]; then scene_h5="$h5"; else rm -f "$h5" "$h5.xmf"; fi
      fi
      run_pysph "$dp" "$steps" "$t" "$r" "$scene_h5"
      echo "pysph_vs_solidus: $scene threads=$t repeat=$r done (load $(load))" >&2
    done
  done
done
mv "$tmp_csv" "$csv"
"$python" -m solidus_studies.benchmark_table "$csv" > "$out/table.md.tmp"
mv "$out/table.md.tmp" "$out/table.md"
echo "pysph_vs_solidus: wrote $csv and $out/table.md" >&2
cat "$out/table.md"
