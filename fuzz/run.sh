#!/usr/bin/env bash
# Runs each fuzz target for SECONDS under ASan + UBSan, from its seed corpus: the case files in
# cases/, small valid meshes and a real checkpoint (each target's --make-seed), a hand-written
# Gmsh file (tests/data/fuzz_seeds/). Prints and writes BUILD/fuzz_report.md: executions and crashes per
# target; exit 1 if any target crashed (its reproducer is saved under BUILD/fuzz_artifacts/).
# The .vtu and .msh readers run VTK's and Gmsh's in a child process (io/isolated_reader.hpp): a
# crash of the library there is an error of the read, not of the target, but the child's copy of
# libFuzzer still saves the input; those are counted as contained and moved to
# BUILD/fuzz_artifacts/contained/.
# Usage: fuzz/run.sh BUILD SECONDS
set -u
build="$1"; seconds="$2"
src="$(cd "$(dirname "$0")/.." && pwd)"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} LSAN_OPTIONS="suppressions=$src/tests/lsan.supp"
report="$build/fuzz_report.md"
mkdir -p "$build/fuzz_artifacts/contained"
printf '| target | seconds | executions | executions/s | crashes | library crashes contained |\n|---|---|---|---|---|---|\n' >"$report"
crashed=0
for t in fuzz_case_file fuzz_native_mesh fuzz_vtu_mesh fuzz_gmsh_mesh fuzz_checkpoint; do
  exe="$build/bin/$t"; corpus="$build/fuzz_corpus/$t"
  mkdir -p "$corpus"
  case "$t" in
    fuzz_case_file) cp "$src"/cases/*.json "$corpus/" ;;
    fuzz_native_mesh) "$exe" --make-seed "$corpus/box.ftm" ;;
    fuzz_vtu_mesh) "$exe" --make-seed "$corpus/box.vtu" ;;
    fuzz_checkpoint) "$exe" --make-seed "$corpus/run.ck" ;;
    *) cp "$src/tests/data/fuzz_seeds/$t"/* "$corpus/" ;;
  esac
  # Inputs that once crashed a target (tests/data/fuzz_regressions/TARGET-*) start its corpus:
  # libFuzzer runs the corpus first, so a regression is a crash before any new input.
  for r in "$src/tests/data/fuzz_regressions/$t"-*; do [ -f "$r" ] && cp "$r" "$corpus/"; done
  log="$build/fuzz_$t.log"
  "$exe" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2560 -max_len=1048576 -print_final_stats=1 \
    -artifact_prefix="$build/fuzz_artifacts/$t-" "$corpus" >"$log" 2>&1
  rc=$?
  execs=$(grep -o 'stat::number_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -n 1)
  [ -n "$execs" ] || execs=$(grep -oE '^#[0-9]+' "$log" | tail -n 1 | tr -d '#')
  n=$([ "$rc" = 0 ] && echo 0 || echo 1)
  crashed=$((crashed + n))
  contained=0
  if [ "$rc" = 0 ]; then
    contained=$(find "$build/fuzz_artifacts" -maxdepth 1 -name "$t-crash-*" | wc -l)
    find "$build/fuzz_artifacts" -maxdepth 1 -name "$t-crash-*" -exec mv -t "$build/fuzz_artifacts/contained" {} +
  fi
  printf '| %s | %s | %s | %s | %s | %s |\n' "$t" "$seconds" "${execs:-?}" "$(( ${execs:-0} / seconds ))" "$n" "$contained" >>"$report"
  [ "$rc" = 0 ] || { echo "$t: crashed (exit $rc); see $log"; grep -m3 -E 'ERROR|runtime error|SUMMARY' "$log"; }
done
cat "$report"
[ "$crashed" = 0 ]
