#!/usr/bin/env bash
# The freetrim command line: help on every subcommand, clear errors for bad input, the --json
# contract of `freetrim mesh`, determinism across processes, and re-import of written meshes.
set -u
exe="$1"; src="$2"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
unset FREETRIM_MESH_CACHE  # (a caller's cache would take the place of the study folder's own; the checks set it where they test it)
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

links_resolve() {  # links_resolve DIR MIN: every src= and href= of DIR/index.html exists, at least MIN of them
  local dir="$1" min="$2" missing=0 count=0
  for l in $(grep -oE '(src|href)="[^"]*"' "$dir/index.html" | sed -E 's/^(src|href)="//; s/"$//'); do
    count=$((count + 1)); [ -f "$dir/$l" ] || { missing=1; echo "FAIL: $dir/index.html links missing $l"; }
  done
  if [ "$missing" = 0 ] && [ "$count" -ge "$min" ]; then passes=$((passes + 1)); else
    fails=$((fails + 1)); echo "FAIL: links of $dir/index.html ($count, wanted >= $min)"; fi
}

check "--help" "$exe" --help
for sub in mesh run schema; do check "$sub --help" "$exe" "$sub" --help; done
check "schema" "$exe" schema
# The note's method as case keys: the note's limiter, and an addition switched off.
check "schema --note" bash -c "'$exe' schema --note | python3 -c 'import json,sys; n=json.load(sys.stdin); assert n[\"flow\"][\"limiter\"] == \"minmod\" and n[\"flow\"][\"positivity_fallback\"] is False'"

cat >"$work/typo.json" <<'JSON'
{ "flow": { "mach": 4, "reference_velocity": "freestream" }, "mesh": { "levle": "coarse" } }
JSON
expect_error "unknown key" 2 'typo.json: key "mesh.levle": unknown key in section "mesh" (did you mean "level"?)' \
  "$exe" mesh "$work/typo.json"
echo '{ "flow": { "mach": 4 } }' >"$work/noref.json"
expect_error "required key" 2 'key "flow.reference_velocity": missing' "$exe" mesh "$work/noref.json"
echo '{ "flow": { "reference_velocity": "freestream" }, "mesh": { "file": "nowhere.msh" } }' >"$work/nofile.json"
expect_error "missing mesh file" 2 'nowhere.msh: no such mesh file' "$exe" mesh "$work/nofile.json"
expect_error "sweep range the wrong way" 1 '--alpha 40:5:0: need dA > 0 and A1 >= A0 (up), or dA < 0 and A1 <= A0 (down)' \
  "$exe" sweep "$src/cases/capsule_coarse.json" --alpha 40:5:0 --out "$work/nosweep"

case="$src/cases/capsule_coarse.json"
check "mesh coarse (1)" "$exe" mesh "$case" --out "$work/a" --json
last=$(tail -n 1 "$work/out")
for key in nodes cells boundary_faces body_faces min_dihedral_deg max_dihedral_deg max_body_vertex_error seconds; do
  if echo "$last" | grep -q "\"$key\":"; then passes=$((passes + 1)); else fails=$((fails + 1)); echo "FAIL: --json lacks $key"; fi
done
check "mesh coarse (2)" "$exe" mesh "$case" --out "$work/b"
check "same mesh bit for bit across processes" cmp "$work/a/mesh.ftm" "$work/b/mesh.ftm"
check "echoed case" grep -q '"reference_velocity": "freestream"' "$work/a/case.json"
# The mesh cache (FREETRIM_MESH_CACHE, set by verify/run_all.sh): made once, then read, the same bits.
check "mesh cache: first call meshes" env FREETRIM_MESH_CACHE="$work/cache" "$exe" mesh "$case" --out "$work/c1"
check "mesh cache: second call reads" env FREETRIM_MESH_CACHE="$work/cache" "$exe" mesh "$case" --out "$work/c2"
check "mesh cache: said so" grep -q '"mesh_cache_file"' "$work/c2/mesh_summary.json"
check "mesh cache: not on the first call" bash -c "! grep -q mesh_cache_file '$work/c1/mesh_summary.json'"
check "mesh cache: same mesh bit for bit" cmp "$work/a/mesh.ftm" "$work/c2/mesh.ftm"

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
# The steady start's largest wall Cp: the body surface's largest, beside Rayleigh's pitot value.
check "free: largest wall Cp and the pitot value" python3 - "$work/free" <<'EOF'
import json, re, sys
d = sys.argv[1]
st = json.load(open(d + "/summary.json"))["steady"]["stagnation"]
m, g = json.load(open(d + "/case.json"))["flow"]["mach"], 1.4
p02 = ((g + 1) ** 2 * m * m / (4 * g * m * m - 2 * (g - 1))) ** (g / (g - 1)) * (1 - g + 2 * g * m * m) / (g + 1)
head = open(d + "/surface.vtu", "rb").read(4000).decode("latin-1")
cp_max = float(re.search(r'Name="cp"[^>]*RangeMax="([^"]+)"', head).group(1))
assert abs(st["cp_pitot"] - (p02 - 1) / (0.5 * g * m * m)) < 1e-12, st
assert abs(st["cp_max"] - cp_max) < 1e-9 * abs(cp_max), (st, cp_max)
assert abs(st["cp_max_over_pitot"] - st["cp_max"] / st["cp_pitot"]) < 1e-15, st
EOF
# Fields at steps 0, 4, 8 and the last (10), and a .pvd naming them all.
check "free: field series" test "$(grep -c '<DataSet' "$work/free/fields.pvd")" = 4
check "free: series files" test -f "$work/free/fields_10.vtu"
# The report of that (unfinished) run: it says so, and every picture it links exists.
check "report of a run" "$exe" report "$work/free"
check "report: says the run is incomplete" grep -q "This run is incomplete" "$work/free/index.html"
links_resolve "$work/free" 4

# The note's explicit scheme runs too.
cat >"$work/explicit.json" <<JSON
{ "mesh": { "file": "$work/a/mesh.ftm" }, "flow": { "reference_velocity": "freestream", "order": 1 },
  "steady": { "max_iterations": 30 },
  "dynamics": { "mode": "free", "time_integration": "explicit", "max_steps": 10, "fields_every": 0 } }
JSON
check "explicit free run" "$exe" run "$work/explicit.json" --out "$work/explicit"
check "explicit: 10 steps" grep -q '"steps": 10' "$work/explicit/summary.json"

# Checkpoints: a run stopped by --max-steps, killed with SIGKILL, or stopped by SIGTERM and then
# resumed writes the same motion history, bit for bit, as the uninterrupted run.
# Second order, so that the limiter's per-step freezing is in the checkpoint too.
cat >"$work/ck.json" <<JSON
{ "mesh": { "file": "$work/a/mesh.ftm" }, "flow": { "reference_velocity": "freestream", "order": 2 },
  "steady": { "max_iterations": 30 },
  "dynamics": { "mode": "free", "max_steps": 12, "inner_iterations": 4, "checkpoint_every": 3, "fields_every": 5 } }
JSON
rows() { if [ -f "$1" ]; then wc -l <"$1"; else echo 0; fi; }
check "checkpoint: uninterrupted run" "$exe" run "$work/ck.json" --out "$work/ck_a"
check "checkpoint: run to step 7" "$exe" run "$work/ck.json" --out "$work/ck_b" --max-steps 7
check "checkpoint: resume to 12" "$exe" run "$work/ck.json" --out "$work/ck_b" --resume
check "checkpoint: --max-steps then --resume, same history" cmp "$work/ck_a/history_motion.csv" "$work/ck_b/history_motion.csv"
"$exe" run "$work/ck.json" --out "$work/ck_c" >"$work/ck_c.log" 2>&1 &
pid=$!
while [ "$(rows "$work/ck_c/history_motion.csv")" -lt 9 ] && kill -0 $pid 2>/dev/null; do sleep 0.1; done
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
check "checkpoint: resume after SIGKILL" "$exe" run "$work/ck.json" --out "$work/ck_c" --resume
check "checkpoint: SIGKILL then --resume, same history" cmp "$work/ck_a/history_motion.csv" "$work/ck_c/history_motion.csv"
"$exe" run "$work/ck.json" --out "$work/ck_d" >"$work/ck_d.log" 2>&1 &
pid=$!
while [ "$(rows "$work/ck_d/history_motion.csv")" -lt 5 ] && kill -0 $pid 2>/dev/null; do sleep 0.1; done
kill -TERM $pid 2>/dev/null; wait $pid; rc=$?
if [ "$rc" = 4 ] || grep -q '"criterion_met"' "$work/ck_d/summary.json"; then passes=$((passes + 1)); else
  fails=$((fails + 1)); echo "FAIL: SIGTERM: exit $rc, wanted 4"; fi
check "checkpoint: resume after SIGTERM" "$exe" run "$work/ck.json" --out "$work/ck_d" --resume
check "checkpoint: SIGTERM then --resume, same history" cmp "$work/ck_a/history_motion.csv" "$work/ck_d/history_motion.csv"
check "checkpoint: same field series" cmp "$work/ck_a/fields.pvd" "$work/ck_d/fields.pvd"
# A resume with a key that changes the flow, mesh or motion is refused before anything is
# written, naming the key with the checkpoint's value and the new one.
sed 's/"mode": "free"/"mode": "free", "time_integration": "explicit"/' "$work/ck.json" >"$work/ck_explicit.json"
expect_error "resume of another scheme" 2 'dynamics.time_integration: "dual_time" -> "explicit"' \
  "$exe" run "$work/ck_explicit.json" --out "$work/ck_a" --resume
sed 's/"mode": "free"/"mode": "free", "rigid_core_radius": 0.5/' "$work/ck.json" >"$work/ck_core.json"
expect_error "resume with another rigid core" 2 'dynamics.rigid_core_radius: 0.0 -> 0.5' \
  "$exe" run "$work/ck_core.json" --out "$work/ck_a" --resume
check "refused resume: history untouched" cmp "$work/ck_a/history_motion.csv" "$work/ck_b/history_motion.csv"
expect_error "resume without a run" 2 'nothing to resume' "$exe" run "$work/ck.json" --out "$work/none" --resume
# A run that met the trim criterion (tolerances so wide that it does at once) is not resumed.
cat >"$work/met.json" <<JSON
{ "mesh": { "file": "$work/a/mesh.ftm" }, "flow": { "reference_velocity": "freestream", "order": 1 },
  "steady": { "max_iterations": 10 },
  "dynamics": { "mode": "free", "max_steps": 8, "inner_iterations": 2, "trim_window": 2, "trim_rate_tol": 1,
                "trim_cm_tol": 1, "fields_every": 0 } }
JSON
check "criterion met at once" "$exe" run "$work/met.json" --out "$work/met"
check "criterion met: in the summary" grep -q '"criterion_met": true' "$work/met/summary.json"
expect_error "resume of a run at trim" 2 'met the trim criterion after' "$exe" run "$work/met.json" --out "$work/met" --resume
# ... unless the case now asks for another criterion: the motion then goes on as if the run had
# had that criterion from the start (the rows but their criterion column are the same bits).
sed 's/"trim_cm_tol": 1,/"trim_cm_tol": 1e-9,/' "$work/met.json" >"$work/strict.json"
sed 's/"trim_window": 2,/"trim_window": 3,/' "$work/strict.json" >"$work/window.json"
expect_error "resume at trim with another window" 2 'only a stricter' "$exe" run "$work/window.json" --out "$work/met" --resume
check "resume at trim with a stricter criterion" "$exe" run "$work/strict.json" --out "$work/met" --resume
check "stricter criterion: on to max_steps" grep -q '"steps": 8' "$work/met/summary.json"
check "stricter criterion: uninterrupted run" "$exe" run "$work/strict.json" --out "$work/strict"
check "stricter criterion: same motion" cmp <(cut -d, -f1-8,10- "$work/met/history_motion.csv") \
  <(cut -d, -f1-8,10- "$work/strict/history_motion.csv")

# The settling band (alpha within the band over the window; so wide here that it holds as soon
# as the window is full): the trim angle is then alpha's mean over the window.
sed 's/"trim_window": 2,/"trim_criterion": "band", "trim_band_time": 0.1, "trim_band_deg": 90,/' "$work/met.json" >"$work/band.json"
check "band criterion run" "$exe" run "$work/band.json" --out "$work/band"
check "band: met" grep -q '"criterion_met": true' "$work/band/summary.json"
band_trim=$(grep -o '"alpha_trim_deg": [-0-9.e]*' "$work/band/summary.json" | cut -d' ' -f2)
band_mean=$(grep -o '"alpha_band_mean_deg": [-0-9.e]*' "$work/band/summary.json" | cut -d' ' -f2)
if [ -n "$band_trim" ] && [ "$band_trim" = "$band_mean" ]; then passes=$((passes + 1)); else
  fails=$((fails + 1)); echo "FAIL: band: trim '$band_trim' is not the window's mean '$band_mean'"; fi
# A run at trim by the band goes on only for a narrower band (the same criterion and windows).
band_steps=$(grep -o '"steps": [0-9]*' "$work/band/summary.json" | tail -n 1 | cut -d' ' -f2)
sed 's/"trim_band_deg": 90,/"trim_band_deg": 45,/' "$work/band.json" >"$work/band_narrower.json"
check "resume at trim with a narrower band" "$exe" run "$work/band_narrower.json" --out "$work/band" --resume
check "narrower band: one step more" grep -q "\"steps\": $((band_steps + 1))" "$work/band/summary.json"
sed 's/"trim_band_deg": 90,/"trim_band_deg": 60,/' "$work/band.json" >"$work/band_looser.json"
expect_error "resume at trim with a looser band" 2 'only a stricter' "$exe" run "$work/band_looser.json" --out "$work/band" --resume

# A shared steady start (steady.start_from): the same motion, bit for bit, as solving it again;
# the start of another case is refused, naming the keys that differ.
python3 -c "import json,sys; a=json.load(open(sys.argv[1])); a['steady']['start_from']=sys.argv[2]; json.dump(a,open(sys.argv[3],'w'))" \
  "$work/ck.json" "$work/ck_a/steady_start.bin" "$work/ck_shared.json"
check "shared start: run" "$exe" run "$work/ck_shared.json" --out "$work/ck_shared"
check "shared start: taken" grep -q '"start_from":' "$work/ck_shared/summary.json"
check "shared start: same history" cmp "$work/ck_a/history_motion.csv" "$work/ck_shared/history_motion.csv"
sed 's/"order": 2/"order": 2, "alpha_deg": 20/' "$work/ck_shared.json" >"$work/ck_other.json"
expect_error "shared start of another case" 2 'differ: /flow/alpha_deg' "$exe" run "$work/ck_other.json" --out "$work/ck_other"

# A study: two initial angles in parallel processes; run again, it keeps what finished.
cat >"$work/study_base.json" <<JSON
{ "name": "base", "mesh": { "file": "$work/a/mesh.ftm" }, "flow": { "reference_velocity": "freestream", "order": 1 },
  "steady": { "max_iterations": 20 }, "dynamics": { "mode": "free", "max_steps": 4, "inner_iterations": 2, "fields_every": 0 } }
JSON
echo "{ \"kind\": \"initial_angle\", \"base_case\": \"$work/study_base.json\", \"initial_angles_deg\": [10, 20], \"parallel\": 2, \"max_steps\": 4,
        \"overrides\": { \"steady\": { \"max_iterations\": 12 } } }" >"$work/study.json"
"$exe" study "$work/study.json" --out "$work/study" >"$work/out" 2>&1
check "study: two runs in the table" test "$(grep -c '"run": "base_alpha' "$work/study/study.json")" = 2
check "study: the runs' own folders" test -f "$work/study/base_alpha20/summary.json"
check "study: overrides merged into each run" grep -q '"iterations": 12,' "$work/study/base_alpha20/summary.json"
check "report of a study" "$exe" report "$work/study"
links_resolve "$work/study" 1
"$exe" study "$work/study.json" --out "$work/study" >"$work/study_again.log" 2>&1
check "study: a second call keeps finished runs" grep -q "base_alpha10: done before" "$work/study_again.log"
# Every member runs the study's own binary, even when the file it was started from is replaced
# during the study (a rebuild): the later members would otherwise run another program.
cp "$exe" "$work/ft_copy"
echo "{ \"kind\": \"initial_angle\", \"base_case\": \"$work/study_base.json\", \"initial_angles_deg\": [10, 20, 30], \"parallel\": 1, \"max_steps\": 4,
        \"overrides\": { \"steady\": { \"max_iterations\": 12 } } }" >"$work/study_swap.json"
"$work/ft_copy" study "$work/study_swap.json" --out "$work/study_swap" >"$work/study_swap.log" 2>&1 &
swap_pid=$!
for _ in $(seq 1 600); do [ -f "$work/study_swap/base_alpha10/run.log" ] && break; sleep 0.05; done
rm -f "$work/ft_copy" && printf '#!/bin/sh\nexit 99\n' >"$work/ft_copy" && chmod +x "$work/ft_copy"
wait "$swap_pid"
check "study: the members run the study's binary after its file is replaced" \
  test "$(grep -c 'base_alpha[0-9]*: exit 0' "$work/study_swap.log")" = 3
# The report of a verification folder (results written by hand: the report's logic, not the
# programs'): a failed check and a log without a result are FAILED in the table and in
# summary.json, the study's own report is linked and its pictures shown, and the summary exits 1.
mkdir -p "$work/verify"
cp -r "$work/study" "$work/verify/initial_angles"
"$exe" study "$work/study.json" --out "$work/study" --json | tail -n 1 >"$work/verify/initial_angles.log"
echo '{"name":"freestream-moving","steps":4,"motions":[{"scheme":"explicit","motion":"whole-mesh rotation","max_rel_deviation":1e-15,"history_step":[1,2,3,4],"history_deviation":[0,1e-16,2e-16,1e-15],"history_deviation_gcl_off":[1e-5,2e-5,3e-5,4e-5]}],"max_rel_deviation":1e-15,"max_rel_deviation_gcl_off":4e-5,"passed":true}' >"$work/verify/freestream_moving.log"
echo '{"name":"temporal-order","observed_order":1.2,"passed":false}' >"$work/verify/temporal_order.log"
echo '{"name":"cone15","cp_exact":0.2,"levels":[{"level":"coarse","cells":10,"rel_error":0.01,"cp_profile":[{"x":0.325,"cp":0.21},{"x":0.375,"cp":0.2}]}],"rel_error":0.01,"threshold":0.03,"passed":true}' >"$work/verify/cone15.log"
# Two flows at one angle (a failed uniqueness check): the report lists each start's flow.
echo '{"name":"uniqueness","level":"fine","cells":10,"flux":"van_leer","alpha_deg":24,"tolerance_cm":1e-8,"starts":[{"start":"free stream","cm":5.7e-4,"cy":-1.3e-4,"surface_cp_peak":{"cp":1.8,"x":0.03,"r":0.3,"azimuth_deg":2},"residual_drop_orders":10.6,"iterations":2638},{"start":"a free run","cm":-1.12e-3,"cy":-1.35e-3,"surface_cp_peak":{"cp":1.98,"x":0.05,"r":0.38,"azimuth_deg":-20},"residual_drop_orders":7.9,"iterations":2740}],"cm_spread":1.69e-3,"pressure_difference":0.3,"pressure_difference_cell":{"cell":5,"x":[-0.1,0.3,0.3]},"criterion":"Cm from 2 starts within 1e-08","measured":1.69e-3,"passed":false}' >"$work/verify/uniqueness.log"
echo "a program that stopped before its result" >"$work/verify/broken.log"
check "report of a verification folder" "$exe" report "$work/verify"
check "verification: three checks failed" grep -q '"checks_failed": 3' "$work/verify/summary.json"
check "verification: the uniqueness check's starts listed" grep -q "One flow per angle" "$work/verify/index.html"
check "verification: each start's flow, where its pressure peaks" \
  grep -q '<td>a free run</td><td>-0.00112</td><td>-0.00135</td><td>1.98</td><td>0.38</td><td>-20</td>' "$work/verify/index.html"
check "verification: where the two flows differ" grep -q 'in cell 5 at (-0.1, 0.3, 0.3)' "$work/verify/index.html"
check "verification: FAILED in the table" grep -q '>FAILED<' "$work/verify/index.html"
check "verification: the study's report linked" grep -q 'href="initial_angles/index.html"' "$work/verify/index.html"
check "verification: deviation against step drawn" test -f "$work/verify/freestream_moving_explicit.png"
links_resolve "$work/verify" 5
python3 "$src/verify/summarize.py" "$work/verify" >"$work/summary.txt" 2>&1; rc=$?
if [ "$rc" = 1 ] && grep -q "of 6 checks passed" "$work/summary.txt"; then passes=$((passes + 1)); else
  fails=$((fails + 1)); echo "FAIL: verification summary (exit $rc, wanted 1)"; cat "$work/summary.txt"; fi

# A study of cases that differ only in their dynamics: the second takes the first one's steady start.
sed 's/"name": "base"/"name": "damped"/; s/"max_steps": 4,/"max_steps": 4, "damping": 0.05,/' "$work/study_base.json" >"$work/study_damped.json"
echo "{ \"kind\": \"cases\", \"cases\": [\"$work/study_base.json\", \"$work/study_damped.json\"] }" >"$work/study_cases.json"
"$exe" study "$work/study_cases.json" --out "$work/study_cases" >"$work/out" 2>&1  # (exit 1: the runs stop at max_steps)
check "study of cases: two runs" test "$(grep -c '"run": "' "$work/study_cases/study.json")" = 2
check "study of cases: the steady start shared" grep -q '"start_from": ".*study_cases/base/steady_start.bin"' "$work/study_cases/damped/summary.json"
check "study of cases: the same start" cmp "$work/study_cases/base/history.csv" "$work/study_cases/damped/history.csv"
# A member's case changed after it ran: its results are of another case, refused; --force runs it again.
sed -i 's/"damping": 0.05,/"damping": 0.07,/' "$work/study_damped.json"
expect_error "study: a changed member refused" 2 'the runs damped (dynamics.damping: 0.05 -> 0.07) were made with another case' \
  "$exe" study "$work/study_cases.json" --out "$work/study_cases"
"$exe" study "$work/study_cases.json" --out "$work/study_cases" --force >"$work/study_force.log" 2>&1
check "study --force: the changed member run again" grep -q "damped: running again (--force)" "$work/study_force.log"
check "study --force: the unchanged member kept" grep -q "base: done before" "$work/study_force.log"
check "study --force: the new case in the table's run" grep -q '"damping": 0.07' "$work/study_cases/damped/case.json"

echo "{ \"kind\": \"initial_angle\", \"base_case\": \"$work/study_base.json\", \"initial_angle_deg\": [10] }" >"$work/study_typo.json"
expect_error "study: unknown key" 2 'key "initial_angle_deg": unknown key (did you mean "initial_angles_deg"?)' \
  "$exe" study "$work/study_typo.json" --out "$work/study_typo"

# A mesh study from static trims on a family of its own (mesh keys per level, very coarse here):
# one steady run per level and angle, each level's trim from its Cm, Richardson over the three.
cat >"$work/static_base.json" <<JSON
{ "name": "st", "mesh": { "level": "coarse" }, "flow": { "reference_velocity": "freestream" },
  "steady": { "solver": "lu_sgs", "first_order_iterations": 10, "residual_orders": 1, "cm_window": 100000, "max_iterations": 200 } }
JSON
echo "{ \"kind\": \"mesh\", \"base_case\": \"$work/static_base.json\", \"trim_from\": \"static\", \"static_angles_deg\": [14, 34],
        \"levels\": [ {\"name\": \"x1\", \"mesh\": {\"level\": \"custom\", \"size_scale\": 2.7}},
                      {\"name\": \"x2\", \"mesh\": {\"level\": \"custom\", \"size_scale\": 2.1}},
                      {\"name\": \"x3\", \"mesh\": {\"level\": \"custom\", \"size_scale\": 1.62}} ], \"parallel\": 2 }" >"$work/static.json"
"$exe" study "$work/static.json" --out "$work/static" --json >"$work/static.log" 2>&1
check "static mesh study: a steady run per level and angle" test "$(grep -c '"run": "st_' "$work/static/study.json")" = 6
check "static mesh study: the runs are fixed" grep -q '"mode": "fixed"' "$work/static/st_x2_alpha34/case.json"
check "static mesh study: one mesh per level, made once" test "$(ls "$work/static/mesh_cache"/*.ftm | wc -l)" = 3
check "static mesh study: each level has its trim" test "$(tail -n 1 "$work/static.log" | grep -o '"alpha_trim_deg":' | wc -l)" = 3
check "static mesh study: extrapolated" grep -q '"alpha_trim_extrapolated_deg": [0-9]' "$work/static/study.json"
check "report of a static mesh study" "$exe" report "$work/static"
check "static mesh study: its levels in the report" grep -q '<h2[^>]*>Levels' "$work/static/index.html"
echo "{ \"kind\": \"mesh\", \"base_case\": \"$work/static_base.json\", \"levels\": [\"coarse\", \"fine\"] }" >"$work/study_two.json"
expect_error "mesh study: three levels at least" 2 'key "levels": at least three mesh levels' \
  "$exe" study "$work/study_two.json" --out "$work/study_two"

# A short first-order steady run on the coarse capsule: it runs, writes its history and loads.
cat >"$work/steady.json" <<JSON
{ "mesh": { "file": "$work/a/mesh.ftm" }, "flow": { "reference_velocity": "freestream", "order": 1 },
  "steady": { "max_iterations": 150, "history_every": 10 } }
JSON
check "steady first-order run" "$exe" run "$work/steady.json" --out "$work/steady" --json
check "history written" test "$(wc -l <"$work/steady/history.csv")" -ge 15
check "loads in the summary" grep -q '"cm":' "$work/steady/summary.json"

# Adaptation to a short steady flow on a generated coarse mesh (not converged: said so): the size
# field, the adapted case, its mesh near the asked-for count, and the static-trim study. Runs on
# an imported mesh are refused (the bound it was made with is unknown).
expect_error "adapt: a run on an imported mesh" 2 "adapt takes runs on a generated mesh" \
  "$exe" adapt "$work/steady" --cells 70000 --out "$work/adapt_file"
cat >"$work/steady_generated.json" <<JSON
{ "mesh": { "level": "coarse" }, "flow": { "reference_velocity": "freestream", "order": 1 },
  "steady": { "max_iterations": 30 } }
JSON
check "steady run on a generated mesh" "$exe" run "$work/steady_generated.json" --out "$work/steady_generated"
check "adapt" bash -c "'$exe' adapt '$work/steady_generated' --cells 70000 --out '$work/adapt' >'$work/adapt.log' 2>&1"
check "adapt: unconverged flow said" grep -q "stopped at its iteration limit" "$work/adapt.log"
check "adapt: outputs" test -s "$work/adapt/size_field.bin" -a -s "$work/adapt/study.json" -a -s "$work/adapt/mesh/mesh.ftm"
check "adapt: cells within 5 % of the target" python3 -c "
import json, sys
a = json.load(open('$work/adapt/adapt.json'))
sys.exit(0 if abs(a['cells'] / 70000 - 1) <= 0.05 else 1)"
# With the body sized by the wall pressure, half as many faces again as the background's asked:
# the field expects them, and the mesh has a tenth more body faces than the background or more
# (where the sizes go on the body: the unit tests).
body_faces=$(python3 -c "import json; print(int(1.5 * json.load(open('$work/steady_generated/mesh_summary.json'))['body_faces']))")
check "adapt --body-faces" "$exe" adapt "$work/steady_generated" --cells 70000 --body-faces "$body_faces" --out "$work/adapt_body"
check "adapt --body-faces: the body refined" python3 -c "
import json, sys
a = json.load(open('$work/adapt_body/adapt.json'))
b = json.load(open('$work/steady_generated/mesh_summary.json'))['body_faces']
ok = abs(a['body']['expected_faces'] / $body_faces - 1) < 1e-3 and a['body']['background_faces'] == b
sys.exit(0 if ok and a['mesh']['body_faces'] > 1.1 * b else 1)"

# The modified-Newtonian estimate: a stable trim and slope, as JSON.
check "estimate" bash -c "'$exe' estimate '$src/cases/note_case3.json' --json >'$work/estimate.out'"
check "estimate: a stable trim" python3 -c "
import json, sys
e = json.loads(open('$work/estimate.out').read().splitlines()[-1])
sys.exit(0 if e['alpha_trim_deg'] > 0 and e['dcm_dalpha_per_rad'] < 0 and len(e['scan']['cm']) == 91 else 1)"

# METIS's partitions of the coarse mesh: every cell owned once, ghosts and neighbours growing with
# the parts, a modelled efficiency in (0, 1]; part counts the mesh cannot hold refused.
check "partition" bash -c "'$exe' partition --level coarse --parts 2,4 --case '$src/cases/note_case3.json' --json >'$work/partition.out'"
check "partition: the parts hold the mesh" python3 -c "
import json, sys
r = json.loads(open('$work/partition.out').read().splitlines()[-1])
p2, p4 = r['partitions']
ok = abs(p2['mean_owned'] * 2 - r['cells']) < 1e-6 and p2['max_owned'] >= p2['mean_owned']
ok = ok and 0 < p2['ghosts_per_owned'] < p4['ghosts_per_owned'] and p2['max_neighbours'] == 1
ok = ok and all(0 < x['efficiency'] <= 1 for x in r['partitions'] + r['extrapolated'])
sys.exit(0 if ok else 1)"
expect_error "partition: more parts than cells" 1 "parts for a mesh of" "$exe" partition --level coarse --parts 1000000

# The trim solver on the coarse mesh at first order: its angle, then a steady run from the free
# stream at that angle has Cm within what the tolerance allows (1e-4 deg times the slope).
cat >"$work/trim.json" <<JSON
{ "mesh": { "file": "$work/a/mesh.ftm" }, "flow": { "reference_velocity": "freestream", "order": 1 },
  "dynamics": { "mode": "trim" }, "steady": { "solver": "lu_sgs", "residual_orders": 8, "max_iterations": 3000 } }
JSON
check "trim mode" "$exe" run "$work/trim.json" --out "$work/trim"
check "trim mode: converged" python3 -c "
import json, sys
t = json.load(open('$work/trim/summary.json'))['trim']
sys.exit(0 if t['converged'] and t['angle_updates'] >= 2 else 1)"
alpha=$(python3 -c "import json; print(repr(json.load(open('$work/trim/summary.json'))['trim']['alpha_trim_deg']))")
sed "s/\"mode\": \"trim\"/\"mode\": \"fixed\"/; s/\"order\": 1/\"order\": 1, \"alpha_deg\": $alpha/" "$work/trim.json" >"$work/trim_fixed.json"
check "steady run at the trim" "$exe" run "$work/trim_fixed.json" --out "$work/trim_fixed"
check "trim mode: Cm there is zero to the tolerance" python3 -c "
import json, sys
s = json.load(open('$work/trim_fixed/summary.json'))['steady']
sys.exit(0 if abs(s['cm']) < 1e-4 * 3.1416 / 180 * 0.3 else 1)"
cat >"$work/trim_start.json" <<JSON
{ "mesh": { "file": "$work/a/mesh.ftm" }, "flow": { "reference_velocity": "freestream" },
  "dynamics": { "mode": "trim" }, "steady": { "start_from": "$work/trim/steady_start.bin" } }
JSON
expect_error "trim mode: no steady.start_from" 2 'key "steady.start_from": not taken with dynamics.mode "trim"' \
  "$exe" run "$work/trim_start.json" --out "$work/trim_start"
# Critical damping from the estimate's slope, the fitted-oscillator criterion's columns (a few steps).
cat >"$work/critical.json" <<JSON
{ "mesh": { "file": "$work/a/mesh.ftm" }, "flow": { "reference_velocity": "freestream", "order": 1 },
  "dynamics": { "mode": "free", "damping": "critical", "trim_criterion": "fit", "inner_solver": "lu_sgs" },
  "steady": { "solver": "lu_sgs", "max_iterations": 200 } }
JSON
check "critical damping" "$exe" run "$work/critical.json" --out "$work/critical" --max-steps 3
check "critical damping: c = 2 sqrt(I k) less the flow's own, in the summary" python3 -c "
import json, sys
d = json.load(open('$work/critical/summary.json'))['damping']
qs = 0.5 * 3.14159265358979 / 4
k, flow = -qs * d['dcm_dalpha_per_rad'], -qs * d['cm_q']
sys.exit(0 if d['rule'] == 'critical' and abs(d['damping'] - max(0, 2 * (0.1 * k) ** 0.5 - flow)) < 1e-12 and d['damping_ratio'] == 1 else 1)"
check "fitted-trim columns in the motion history" grep -q "fit_trim_deg,fit_swing_deg" "$work/critical/history_motion.csv"
echo '{ "flow": { "reference_velocity": "freestream" }, "dynamics": { "damping": "critcal" } }' >"$work/damping.json"
expect_error "damping: a word that is not a rule" 2 'key "dynamics.damping": expected number >= 0 and <= 1e+06 or one of {"critical", "optimal"}' \
  "$exe" mesh "$work/damping.json"

echo "$passes passed, $fails failed"
[ "$fails" = 0 ]
