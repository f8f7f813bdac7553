#!/usr/bin/env bash
# The freetrim command line: help on every subcommand, clear errors for bad input, the --json
# contract of `freetrim mesh`, determinism across processes, and re-import of written meshes.
set -u
exe="$1"; src="$2"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fails=0; passes=0
check() {  # check NAME COMMAND... : the command must succeed
  local name="$1"; shift
  if "$@" >"$work/out" 2>"$work/err"; then passes=$((passes + 1)); else
    fails=$((fails + 1)); echo "FAIL: $name"; tail -n 5 "$work/out" "$work/err"; fi
}
expect_error() {  # expect_error NAME EXIT_CODE PATTERN COMMAND...
  local name="$1" code="$2" pattern="$3"; shift 3
  "$@" >"$work/out" 2>"$work/err"; local rc=$?
  if [ "$rc" = "$code" ] && grep -q -- "$pattern" "$work/err"; then passes=$((passes + 1)); else
    fails=$((fails + 1)); echo "FAIL: $name (exit $rc, wanted $code and '$pattern')"; cat "$work/err"; fi
}

check "--help" "$exe" --help
for sub in mesh run schema; do check "$sub --help" "$exe" "$sub" --help; done
check "schema" "$exe" schema

cat >"$work/typo.json" <<'JSON'
{ "flow": { "mach": 4, "reference_velocity": "freestream" }, "mesh": { "levle": "coarse" } }
JSON
expect_error "unknown key" 2 'typo.json: key "mesh.levle": unknown key in section "mesh" (did you mean "level"?)' \
  "$exe" mesh "$work/typo.json"
echo '{ "flow": { "mach": 4 } }' >"$work/noref.json"
expect_error "required key" 2 'key "flow.reference_velocity": missing' "$exe" mesh "$work/noref.json"
echo '{ "flow": { "reference_velocity": "freestream" }, "mesh": { "file": "nowhere.msh" } }' >"$work/nofile.json"
expect_error "missing mesh file" 2 'nowhere.msh: no such mesh file' "$exe" mesh "$work/nofile.json"

case="$src/cases/capsule_coarse.json"
check "mesh coarse (1)" "$exe" mesh "$case" --out "$work/a" --json
last=$(tail -n 1 "$work/out")
for key in nodes cells boundary_faces body_faces min_dihedral_deg max_dihedral_deg max_body_vertex_error seconds; do
  if echo "$last" | grep -q "\"$key\":"; then passes=$((passes + 1)); else fails=$((fails + 1)); echo "FAIL: --json lacks $key"; fi
done
check "mesh coarse (2)" "$exe" mesh "$case" --out "$work/b"
check "same mesh bit for bit across processes" cmp "$work/a/mesh.ftm" "$work/b/mesh.ftm"
check "echoed case" grep -q '"reference_velocity": "freestream"' "$work/a/case.json"

for f in mesh.vtu mesh.ftm; do
  printf '{ "flow": { "reference_velocity": "freestream" }, "mesh": { "file": "%s" } }\n' "$work/a/$f" >"$work/import.json"
  check "import $f" "$exe" mesh "$work/import.json" --out "$work/import_$f" --json
  cells_i=$(tr -d ' \n' <"$work/import_$f/mesh_summary.json" | grep -o '"cells":[0-9]*')
  if [ "$cells_i" = "$(tr -d ' \n' <"$work/a/mesh_summary.json" | grep -o '"cells":[0-9]*')" ]; then passes=$((passes + 1)); else
    fails=$((fails + 1)); echo "FAIL: import $f changed the cell count ($cells_i)"; fi
done
# Short free and prescribed runs (a few steps after a short first-order start): they run the
# coupled ALE step, write the motion history and a summary that says the criterion was not met.
for mode in free prescribed; do
  cat >"$work/$mode.json" <<JSON
{ "mesh": { "file": "$work/a/mesh.ftm" }, "flow": { "reference_velocity": "freestream", "order": 1 },
  "steady": { "max_iterations": 30 },
  "dynamics": { "mode": "$mode", "max_steps": 10, "history_every": 1, "mesh_motion": "springs", "fields_every": 4 } }
JSON
  check "$mode run" "$exe" run "$work/$mode.json" --out "$work/$mode"
  check "$mode: 10 steps in the summary" grep -q '"steps": 10' "$work/$mode/summary.json"
  check "$mode: criterion not met" grep -q '"criterion_met": false' "$work/$mode/summary.json"
  check "$mode: motion history" test "$(wc -l <"$work/$mode/history_motion.csv")" -ge 10
done
check "free: incomplete" grep -q '"status": "incomplete"' "$work/free/summary.json"
# Fields at steps 0, 4, 8 and the last (10), and a .pvd naming them all.
check "free: field series" test "$(grep -c '<DataSet' "$work/free/fields.pvd")" = 4
check "free: series files" test -f "$work/free/fields_10.vtu"

# A short first-order steady run on the coarse capsule: it runs, writes its history and loads.
cat >"$work/steady.json" <<JSON
{ "mesh": { "file": "$work/a/mesh.ftm" }, "flow": { "reference_velocity": "freestream", "order": 1 },
  "steady": { "max_iterations": 150, "history_every": 10 } }
JSON
check "steady first-order run" "$exe" run "$work/steady.json" --out "$work/steady" --json
check "history written" test "$(wc -l <"$work/steady/history.csv")" -ge 15
check "loads in the summary" grep -q '"cm":' "$work/steady/summary.json"

echo "$passes passed, $fails failed"
[ "$fails" = 0 ]
