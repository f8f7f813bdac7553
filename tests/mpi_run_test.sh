#!/usr/bin/env bash
# freetrim under mpirun on two ranks (coarse capsule, short runs): a run writes its fields as a
# .pvtu over the ranks' pieces and a checkpoint piece per rank; a resumed run continues bit for
# bit; a resume on another number of ranks, the commands that run in one process and a corrupt
# piece are clear errors that end every rank; the report draws the pieces; bench checks the
# ranks' residual against the whole mesh's.
# Usage: mpi_run_test.sh FREETRIM SOURCE_DIR MPIEXEC
set -u
exe="$1"; src="$2"; mpiexec="$3"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
export FREETRIM_MESH_CACHE="$work/cache" OMP_NUM_THREADS=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
mpi=("$mpiexec" --allow-run-as-root --oversubscribe --bind-to none -n 2)
case_file="$src/cases/note_case3.json"
short=(--level coarse --max-iterations 150)
fails=0; passes=0
ok() { passes=$((passes + 1)); }
fail() { fails=$((fails + 1)); echo "FAIL: $*"; }
check() {  # check NAME COMMAND... : the command must succeed
  local name="$1"; shift
  if timeout 300 "$@" >"$work/out" 2>"$work/err"; then ok; else fail "$name"; tail -n 8 "$work/out" "$work/err"; fi
}
expect_error() {  # expect_error NAME PATTERN COMMAND... : a non-zero exit (every rank ended) naming PATTERN
  local name="$1" pattern="$2"; shift 2
  timeout 300 "$@" >"$work/out" 2>"$work/err"; local rc=$?
  if [ "$rc" != 0 ] && [ "$rc" != 124 ] && grep -q -- "$pattern" "$work/err"; then ok; else
    fail "$name (exit $rc, wanted an error naming '$pattern')"; tail -n 8 "$work/err"; fi
}

# A run on two ranks: pieces, .pvtu files, the series, the summary.
check "run on 2 ranks" "${mpi[@]}" "$exe" run "$case_file" "${short[@]}" --max-steps 6 --out "$work/a"
for f in fields.pvtu surface.pvtu fields_0.pvtu pieces/fields_0_of_2.vtu pieces/fields_1_of_2.vtu \
         pieces/checkpoint_0_of_2.bin pieces/checkpoint_1_of_2.bin pieces/steady_start_1_of_2.bin; do
  [ -f "$work/a/$f" ] && ok || fail "run on 2 ranks wrote no $f"
done
grep -q 'file="fields_0.pvtu"' "$work/a/fields.pvd" && ok || fail "fields.pvd does not list the .pvtu series"
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); sys.exit(0 if s['ranks'] == 2 and s['steps'] == 6 else 1)" \
  "$work/a/summary.json" && ok || fail "summary.json: ranks 2 and 6 steps"

# Stopped after 3 steps and resumed to 6 on two ranks: the same history, bit for bit.
check "run to 3 steps" "${mpi[@]}" "$exe" run "$case_file" "${short[@]}" --max-steps 3 --out "$work/b"
check "resume to 6" "${mpi[@]}" "$exe" run "$case_file" "${short[@]}" --max-steps 6 --out "$work/b" --resume
cmp -s "$work/a/history_motion.csv" "$work/b/history_motion.csv" && ok || fail "the resumed history differs"

# A resume in one process of a run on two ranks, and one whose piece on rank 1 is corrupt.
expect_error "resume on 1 process" "resumed on the number of ranks" \
  "$exe" run "$case_file" "${short[@]}" --max-steps 9 --out "$work/b" --resume
head -c 100 "$work/b/pieces/checkpoint_1_of_2.bin" >"$work/cut" && mv "$work/cut" "$work/b/pieces/checkpoint_1_of_2.bin"
expect_error "corrupt piece" "checkpoint_1_of_2.bin" \
  "${mpi[@]}" "$exe" run "$case_file" "${short[@]}" --max-steps 9 --out "$work/b" --resume

# What runs in one process says so under mpirun.
expect_error "mesh on 2 ranks" "runs in one process" "${mpi[@]}" "$exe" mesh "$case_file" --level coarse --out "$work/m"
expect_error "verify cone15 on 2 ranks" "only 'verify distributed'" "${mpi[@]}" "$exe" verify cone15
"$exe" verify distributed >"$work/out" 2>&1
rc=$?
[ "$rc" = 1 ] && grep -q "FAILED.*mpirun -np 2" "$work/out" && ok ||
  fail "verify distributed in one process (exit $rc): fails and says how to run it"

# The report reads the pieces.
check "report of a distributed run" "$exe" report "$work/a"
[ -s "$work/a/cp_final.png" ] && ok || fail "the report drew no cp_final.png from fields.pvtu"

# The distributed benchmark: the ranks' residual is the whole mesh's.
check "bench on 2 ranks" "${mpi[@]}" "$exe" bench --level coarse --repeats 2 --iterations 2 --case "$case_file" --json
tail -n 1 "$work/out" | python3 -c "import json,sys; sys.exit(0 if json.load(sys.stdin)['residual_matches'] else 1)" &&
  ok || fail "bench on 2 ranks: residual_matches"

echo "mpi run: $passes passed, $fails failed"
[ "$fails" = 0 ]
