#!/usr/bin/env bash
# The sanitizer and fuzz runs (docs/reliability.md); CI runs them after tests/run.sh.
#   1. build-asan: the unit and verification tests built with AddressSanitizer (leaks included)
#      and UndefinedBehaviorSanitizer (-O1; the first undefined behaviour stops the program).
#   2. build-fuzz: the libFuzzer targets of tests/fuzz (clang), each run from its seed corpus
#      for SOLIDUS_FUZZ_SECONDS (60) seconds.
# Fails on a failing test, on any sanitizer report (also one from a tool that a test expected
# to fail: every report is written to a file, and any file fails the run) and on any fuzz finding.
set -euo pipefail
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${SOLIDUS_JOBS:-$(nproc)}
fuzz_seconds=${SOLIDUS_FUZZ_SECONDS:-60}
bash "$top/pipelines/setup-debian.sh" --sanitizers

sanitized=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
           "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" -DSOLIDUS_SANITIZE=address,undefined
           -DSOLIDUS_BUILD_BENCHMARKS=OFF
           # The tests are listed when ctest runs, not at build time, whose 5 s limit an
           # instrumented binary on a loaded machine can miss.
           -DCMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE=PRE_TEST)
if command -v ccache >/dev/null; then
  sanitized+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

reports=$top/build-asan/sanitizer-reports
rm -rf "$reports" && mkdir -p "$reports"
export ASAN_OPTIONS="log_path=$reports/asan:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="log_path=$reports/ubsan:print_stacktrace=1:halt_on_error=1"
fail_on_reports() {
  if [ -n "$(ls -A "$1")" ]; then
    for f in "$1"/*; do echo "== $f"; cat "$f"; done >&2
    echo "run-sanitizers: sanitizer reports above ($1)" >&2
    exit 1
  fi
}

echo "== sanitizers: build-asan" >&2
# Without the porosity stage for now: OpenVDB's headers make its instrumented build the longest
# part of the run, and solidus-pores is being rewritten (docs/reliability.md, not yet done).
cmake -S "$top" -B "$top/build-asan" "${sanitized[@]}" -DSOLIDUS_WITH_OPENVDB=OFF >/dev/null
cmake --build "$top/build-asan" -j "$jobs"
# Left out under the sanitizers (docs/reliability.md says why): the pipeline label (whole chains
# of stages, minutes each here, and two need solidus-pores) and the longest verification runs
# (over 30 s each in Release: 3D lattices at rest, dam breaks, the hydrostatic tank, the SPH
# SIGINT resume, the heating energy balance) and six of the seven tanks at rest (minutes each
# here; the one at the default h = 1.3 dp runs). Their code runs under the sanitizers in the
# shorter tests of the same subjects.
heavy='^(Cases/SphLatticeAtRest\.DisplacementGrowsAtTheRateOfTheLinearAnalysis/3D_.*|SphDamBreak\..*'
heavy+='|SphHydrostatic\.MidDepthPressureIsRhoGD|SphInterrupt\.SigintKeepsTheSnapshotsAndTheResumeEqualsAnUninterruptedRun'
heavy+='|HeatingRun\.EnergyBalanceAndControlTracking|Cases/SphHydrostaticTankAtRest\..*/(1|1\.1|1\.38|1\.5|1\.7|2))$'
# The reliability label too: about 75 tool runs each, timed by the wall clock; the writer code
# they drive runs under the sanitizers in the checkpoint and resume tests.
(cd "$top/build-asan" && ctest --output-on-failure -j "$jobs" --timeout 1800 -LE 'pipeline|reliability' -E "$heavy")
fail_on_reports "$reports"

echo "== fuzzing: build-fuzz (clang, libFuzzer, ${fuzz_seconds} s per target)" >&2
cmake -S "$top" -B "$top/build-fuzz" "${sanitized[@]}" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DSOLIDUS_FUZZ=ON -DSOLIDUS_WITH_OPENVDB=OFF >/dev/null
targets=(checkpoint material gmsh config)
cmake --build "$top/build-fuzz" -j "$jobs" --target "${targets[@]/#/fuzz_}"
findings=$top/build-fuzz/fuzz-findings
rm -rf "$findings" && mkdir -p "$findings"
for t in "${targets[@]}"; do
  # New inputs go to a scratch corpus in the build folder; the committed seeds stay as they are.
  scratch=$top/build-fuzz/fuzz-corpus/$t
  mkdir -p "$scratch"
  echo "== fuzz_$t" >&2
  mode=()
  # libhdf5 1.10.8 (Debian 12) loops for ever on some corrupted files (tests/fuzz/hangs/checkpoint,
  # docs/reliability.md): in a child process per batch, a hang of the checkpoint target is logged
  # and the run goes on, while a crash or sanitizer report still ends it. It also crashes on some
  # (tests/fuzz/libhdf5-crashes): this target's run can end on libhdf5's crash, which is why
  # this script is not in CI yet.
  if [ "$t" = checkpoint ]; then mode=(-fork=1 -ignore_timeouts=1 -ignore_ooms=0 -ignore_crashes=0); fi
  # Reports go to stderr here: libFuzzer saves the input that caused one in $findings.
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$top/build-fuzz/tests/fuzz/fuzz_$t" "${mode[@]}" -max_total_time="$fuzz_seconds" -timeout=20 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$findings/$t-" "$scratch" "$top/tests/fuzz/corpus/$t"
done
rm -f "$findings"/checkpoint-timeout-*  # the known libhdf5 hang, above
fail_on_reports "$findings"
echo "run-sanitizers: no sanitizer report, no fuzz finding" >&2
