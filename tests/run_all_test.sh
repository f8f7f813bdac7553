#!/usr/bin/env bash
# verify/run_all.sh's resumption (the full profile takes hours, as its studies run many free oscillations to trim): with a
# stand-in for freetrim that answers every step at once and logs what it was asked, a second call
# runs nothing, a missing or failed step's record makes just that step run again, a step's folder
# survives only if made from the same inputs, changed inputs (the binary) rerun everything, and
# the quick profile and `fresh` never keep anything. The reports are the real freetrim's.
# Usage: run_all_test.sh FREETRIM SOURCE_DIR
set -euo pipefail
real=$(realpath "$1"); src=$(realpath "$2")
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
mock="$work/freetrim"; calls="$work/calls.log"; out="$work/full"
cat >"$mock" <<EOF
#!/usr/bin/env bash
# stand-in for freetrim (run_all_test.sh)
[ "\$1" = report ] && exec "$real" "\$@"
echo "\$*" >>"$calls"
echo "begin \$1 \$2 threads=\${OMP_NUM_THREADS:-all}" >>"$work/order.log"
[ -n "\${MOCK_SLEEP:-}" ] && [ "\$1" != mesh ] && sleep "\$MOCK_SLEEP"
echo "end \$1 \$2" >>"$work/order.log"
[ "\$1" = mesh ] && { echo '{"nodes":1,"cells":1,"body_faces":1,"min_dihedral_deg":1,"max_dihedral_deg":1,"min_radius_ratio":1,"max_body_vertex_error":1,"fluid_volume_mesh":1,"fluid_volume_exact":1}'; exit 0; }
out=""; prev=""; for a in "\$@"; do [ "\$prev" = --out ] && out=\$a; prev=\$a; done
# a study's or sweep's folder: what it held when asked (one line), then mark it as made here
[ -n "\$out" ] && { ls -A "\$out" 2>/dev/null | tr '\n' ' ' >>"$calls"; echo >>"$calls"; mkdir -p "\$out"; touch "\$out/made_by_mock"; }
echo "a step's output"
echo "{\"name\": \"\$1-\$2\", \"passed\": true}"
[ "\${MOCK_FAIL:-}" = "\$2" ] && exit 1
exit 0
EOF
chmod +x "$mock"
# and for mpiexec: the step's command after "-n N", in one process
cat >"$work/mpiexec" <<'EOF'
#!/usr/bin/env bash
while [ "$#" -gt 0 ] && [ "$1" != -n ]; do shift; done
shift 2
exec "$@"
EOF
chmod +x "$work/mpiexec"
export FREETRIM_MPIEXEC="$work/mpiexec"
fail() { echo "FAILED: $*" >&2; exit 1; }
steps_run() { grep -c -E '^(verify|bench|sweep|study|adapt) ' "$calls" || true; }
call() { : >"$calls"; "$src/verify/run_all.sh" "$mock" "$out" "$@" >"$work/run.log" 2>&1 || fail "run_all.sh $* exited $? (see below)"$'\n'"$(tail -20 "$work/run.log")"; }
profile() { python3 -c "import json,sys; print(json.load(open('$out/profile.json'))['$1'])"; }

call full
n=$(steps_run); [ "$n" -ge 10 ] || fail "the first call ran $n steps"
[ "$(ls "$out"/*.step | wc -l)" = "$n" ] || fail "not one record per step"
[ "$(profile steps_kept)" = 0 ] || fail "the first call kept steps"
first_seconds=$(profile steps_seconds)
echo "first call: $n steps, each with its record"

call full
[ "$(steps_run)" = 0 ] || fail "the second call ran $(steps_run) steps: $(cat "$calls")"
[ "$(profile steps_kept)" = "$n" ] || fail "the second call kept $(profile steps_kept) of $n"
[ "$(profile steps_seconds)" = "$first_seconds" ] || fail "kept steps' seconds changed"
[ -f "$out/index.html" ] && [ -f "$out/summary.json" ] || fail "no report from kept steps"
python3 -c "import json; s = json.load(open('$out/summary.json')); assert len(s['checks']) >= $n - 1, s" ||
  fail "the report of kept steps lacks checks"
echo "second call: nothing run, $n kept, report and summary written"

rm "$out/five_cases.step"; touch "$out/five_cases/finished_member"
call full
[ "$(steps_run)" = 1 ] && grep -q '^study cases/study_five_cases.json' "$calls" || fail "a missing record: $(cat "$calls")"
grep -q finished_member "$calls" || fail "the study's folder (same inputs) was not kept"
echo "a missing record: that step alone ran again, its folder kept"

rm "$out/cone15.step"; MOCK_FAIL=cone15 call full
[ "$(sed -n 3p "$out/cone15.step")" = 1 ] || fail "a failed step's record does not say so"
call full
[ "$(steps_run)" = 1 ] && grep -q '^verify cone15' "$calls" || fail "a failed step was kept: $(cat "$calls")"
echo "a failed step runs again"

echo "# changed" >>"$mock"
call full
[ "$(steps_run)" = "$n" ] || fail "changed inputs: $(steps_run) of $n steps ran"
grep -q -E 'finished_member|made_by_mock' "$calls" && fail "a folder made from other inputs was kept"
echo "changed inputs: every step ran, every folder started empty"

call full fresh
[ "$(steps_run)" = "$n" ] || fail "fresh: $(steps_run) of $n steps ran"
grep -q made_by_mock "$calls" && fail "fresh: a folder was kept"
echo "fresh: every step ran"

out="$work/quick"
call quick; : >"$work/order.log"; MOCK_SLEEP=1 call quick
[ "$(steps_run)" -ge 5 ] || fail "the quick profile's second call ran $(steps_run) steps"
grep -q made_by_mock "$calls" && fail "the quick profile kept a folder"
echo "quick: always recomputed"
# Two steps at a time, never three, each on one thread; bench by itself on every core; the
# profile lists the steps in the script's order, whatever order they ended in.
most=$(awk '$1 == "begin" && $2 != "mesh" {n++; if (n > m) m = n} $1 == "end" && $2 != "mesh" {n--} END {print m}' "$work/order.log")
[ "$most" = 2 ] || fail "the quick profile ran $most steps at once: $(cat "$work/order.log")"
grep -q '^begin bench .* threads=all$' "$work/order.log" || fail "bench did not have every core"
awk '/^begin bench/ {b = NR} /^end bench/ {e = NR} END {exit !(e == b + 1)}' "$work/order.log" || fail "bench ran beside another step"
grep '^begin verify' "$work/order.log" | grep -v -q 'threads=1$' && fail "a step beside another had more than one thread"
recorded=$(python3 -c "import json; print(' '.join(s['name'] for s in json.load(open('$out/profile.json'))['steps']))")
# (the quick profile's steps are the script's last ones)
# (distributed_step: the step distributed where an MPI launcher is)
listed=$(grep -oE '^  (step [a-z0-9_]+|distributed_step)' "$src/verify/run_all.sh" | sed 's/^  distributed_step/  step distributed/' |
  awk '{print $2}' | tail -n "$(echo $recorded | wc -w)" | xargs)
[ "$listed" = "$recorded" ] || fail "profile.json's steps ($recorded) are not in the script's order ($listed)"
echo "quick: two steps at a time on one thread each, bench alone, listed in order"

"$src/verify/run_all.sh" "$mock" "$out" full again >/dev/null 2>&1 && fail "a bad fourth argument was accepted"
echo "PASSED"
