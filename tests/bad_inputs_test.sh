#!/usr/bin/env bash
# Bad inputs on the command line, tried as a hostile but fair user would: each must get a clear
# message (naming the file, the key or the cell) and its exit code, within a time limit (no
# hang), without a crash, and without touching the outputs already there. The table of what each
# gets is generated from these runs: with TABLE (third argument) it is written there (make
# bad-inputs-table writes docs/bad_inputs.md); otherwise it is compared with docs/bad_inputs.md,
# so that the table in the docs is always what the program does.
set -u
exe="$1"; src="$2"; table_out="${3:-}"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
forge="python3 $src/tests/bad_inputs/forge.py"
fails=0; passes=0; rows=""
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}

# bad INPUT CODE PATTERN COMMAND...: the command must exit with CODE within 120 s, stderr matching
# PATTERN; the row goes into the table (the temporary folder written <tmp>, the source folder <src>).
bad() {
  local input="$1" code="$2" pattern="$3"; shift 3
  timeout 120 "$@" >"$work/out" 2>"$work/err" </dev/null; local rc=$?
  local msg; msg=$(grep -m1 -a '^error:' "$work/err" | sed "s|$work|<tmp>|g; s|$src|<src>|g" | cut -c1-400)
  [ -n "$msg" ] || msg="(stdout) $(tail -n 1 "$work/out" | sed "s|$work|<tmp>|g; s|$src|<src>|g" | cut -c1-300)"
  if [ "$rc" = "$code" ] && grep -a -q -- "$pattern" "$work/err" "$work/out"; then passes=$((passes + 1)); else
    fails=$((fails + 1)); echo "FAIL: $input (exit $rc, wanted $code and '$pattern')"; head -c 2000 "$work/err"; echo; fi
  rows+="| $input | $rc | ${msg//|/\\|} |"$'\n'
}
check() {  # check NAME COMMAND...
  local name="$1"; shift
  if "$@" >"$work/out.c" 2>&1; then passes=$((passes + 1)); else
    fails=$((fails + 1)); echo "FAIL: $name"; tail -n 5 "$work/out.c"; fi
}

"$exe" mesh "$src/cases/capsule_coarse.json" --out "$work/a" >/dev/null 2>&1 || { echo "FAIL: meshing"; exit 1; }
ftm="$work/a/mesh.ftm"
# case NAME MESH [EXTRA JSON for the top level]: a short run's case file
case_file() {
  cat >"$work/$1.json" <<JSON
{ "mesh": { "file": "$2" }, "flow": { "reference_velocity": "freestream", "order": 1 },
  "steady": { "max_iterations": 10 }${3:+, $3} }
JSON
}
motion='"dynamics": { "mode": "free", "max_steps": 6, "inner_iterations": 2, "checkpoint_every": 2, "fields_every": 3 }'

# --- mesh files ---
$forge ftm-tag "$ftm" "$work/tag_huge.ftm" 0 1000000000
case_file tag_huge "$work/tag_huge.ftm"
bad ".ftm boundary tag 10^9" 2 "boundary face 0 has tag 1000000000" "$exe" run "$work/tag_huge.json" --out "$work/o1"
check "bad mesh: nothing written" test ! -e "$work/o1"
$forge ftm-tag "$ftm" "$work/tag_neg.ftm" 5 -7
case_file tag_neg "$work/tag_neg.ftm"
bad ".ftm boundary tag -7" 2 "boundary face 5 has tag -7" "$exe" run "$work/tag_neg.json" --out "$work/o2"
$forge ftm-tag "$ftm" "$work/tag_zero.ftm" 7 0
case_file tag_zero "$work/tag_zero.ftm"
bad ".ftm boundary tag 0" 2 "boundary face 7 has tag 0" "$exe" run "$work/tag_zero.json" --out "$work/o3"
$forge ftm-all-tags "$ftm" "$work/no_body.ftm" 2
case_file no_body "$work/no_body.ftm"
bad ".ftm without body faces" 2 "0 body faces (tag 1)" "$exe" run "$work/no_body.json" --out "$work/o4"
$forge ftm-all-tags "$ftm" "$work/no_farfield.ftm" 1
case_file no_farfield "$work/no_farfield.ftm"
bad ".ftm without far-field faces" 2 "0 far-field faces (tag 2)" "$exe" mesh "$work/no_farfield.json" --out "$work/o5"
for mode in short-tags tet3 id64; do $forge vtu "$ftm" "$work/$mode.vtu" $mode; case_file "vtu_$mode" "$work/$mode.vtu"; done
bad ".vtu boundary_tag shorter than the cells" 2 "corrupt .vtu" "$exe" mesh "$work/vtu_short-tags.json" --out "$work/o6"
bad ".vtu tetrahedron with 3 point ids" 2 "(a tetrahedron) has 3 points, not 4" "$exe" mesh "$work/vtu_tet3.json" --out "$work/o7"
bad ".vtu point id 2^32 + k" 2 "refers to point 42949" "$exe" mesh "$work/vtu_id64.json" --out "$work/o8"
case_file gmsh_crash "$src/tests/data/meshes/msh2_more_nodes_than_declared.msh"
bad ".msh (MSH2) listing more nodes than declared" 2 "Gmsh's reader crashed on it" "$exe" mesh "$work/gmsh_crash.json" --out "$work/o8b"
case_file devzero /dev/zero.msh
ln -s /dev/zero "$work/zero.msh"; case_file devzero "$work/zero.msh"
bad "mesh.file a link to /dev/zero (.msh)" 2 "is a device" "$exe" mesh "$work/devzero.json" --out "$work/o9"
mkfifo "$work/pipe.ftm"; case_file fifo "$work/pipe.ftm"
bad "mesh.file a FIFO" 2 "is a FIFO" "$exe" mesh "$work/fifo.json" --out "$work/o10"
mkdir "$work/folder.ftm"; case_file folder "$work/folder.ftm"
bad "mesh.file a folder" 2 "is a folder" "$exe" mesh "$work/folder.json" --out "$work/o11"

# --- a full disk: a file-size limit stands for it (writes past it fail with EFBIG, SIGXFSZ ignored);
# each limit is just below the size of one output of a reference run, above those written before it ---
case_file disk "$ftm"
"$exe" run "$work/disk.json" --out "$work/disk_ref" >/dev/null 2>&1 || { fails=$((fails + 1)); echo "FAIL: the reference run for the full-disk rows"; }
kib() { echo $(( $(stat -c %s "$work/disk_ref/$1") / 1024 - 1 )); }
for f in mesh.ftm fields.vtu steady_start.bin; do
  bad "disk full while writing $f" 1 "$f: write failed (File too large)" \
    bash -c 'trap "" XFSZ; ulimit -f "$0"; exec "$@"' "$(kib $f)" "$exe" run "$work/disk.json" --out "$work/disk_$f"
  check "disk full at $f: no summary.json" test ! -e "$work/disk_$f/summary.json"
  check "disk full at $f: no half file" test ! -e "$work/disk_$f/$f"
done

# --- case files ---
python3 -c "import sys; open(sys.argv[1],'w').write('{\"name\": ' + '['*100000 + ']'*100000 + '}')" "$work/deep.json"
bad "case file nested 100 000 deep" 2 "nested deeper than 32 levels" "$exe" mesh "$work/deep.json" --out "$work/o12"
python3 -c "import sys; open(sys.argv[1],'w').write('{\"flow\": {\"mach\": \"' + 'x'*(50<<20) + '\"}}')" "$work/long.json"
bad "case file with a 50 MB value" 2 "larger than\|at most 16 MiB" "$exe" mesh "$work/long.json" --out "$work/o13"
python3 -c "import sys; open(sys.argv[1],'w').write('{\"flow\": {\"mach\": \"' + 'x'*(1<<20) + '\"}}')" "$work/long1.json"
bad "case file with a 1 MB value" 2 'key "flow.mach": expected number' "$exe" mesh "$work/long1.json" --out "$work/o14"
check "long value: message cut" test "$(wc -c <"$work/err")" -lt 1000
echo '{ "name": "../../x", "flow": { "reference_velocity": "sound" } }' >"$work/pathname.json"
bad "case name ../../x" 2 'key "name": a run.s name must be a plain file name' "$exe" mesh "$work/pathname.json"
ln -s /dev/zero "$work/zero.json"
bad "case file a link to /dev/zero" 2 "is a device" "$exe" mesh "$work/zero.json" --out "$work/o15"

# --- sweeps and studies ---
bad "sweep --alpha 0:1e-9:10" 1 "a sweep takes at most 10000" "$exe" sweep "$src/cases/capsule_coarse.json" --alpha 0:1e-9:10 --out "$work/o16"
bad "sweep --alpha 170:10:400" 1 "angles must lie in -180 .. 180" "$exe" sweep "$src/cases/capsule_coarse.json" --alpha 170:10:400 --out "$work/o17"
case_file member "$ftm" "\"name\": \"../../escaped\""
echo "{ \"kind\": \"cases\", \"cases\": [\"$work/member.json\"] }" >"$work/study_escape.json"
bad "study member named ../../escaped" 2 "a run's name must be a plain file name" "$exe" study "$work/study_escape.json" --out "$work/s1/study"
check "study member: nothing written outside the study" test ! -e "$work/escaped.json" -a ! -e "$work/s1/escaped.json"
echo "{ \"kind\": \"cases\", \"cases\": [\"$work/member.json\"], \"parallel\": \"two\" }" >"$work/study_parallel.json"
bad "study \"parallel\": \"two\"" 2 'key "parallel": must be an integer' "$exe" study "$work/study_parallel.json" --out "$work/s2"

# --- resume ---
case_file ck "$ftm" "$motion"
"$exe" run "$work/ck.json" --out "$work/ck" --max-steps 4 >/dev/null 2>&1 || { echo "FAIL: run to resume"; fails=$((fails + 1)); }
cp "$work/ck/history_motion.csv" "$work/ck_history.csv"; cp "$work/ck/case.json" "$work/ck_case.json"
sed 's/"order": 1/"order": 1, "mach": 5/' "$work/ck.json" >"$work/ck_mach.json"
bad "--resume with another flow.mach" 2 "flow.mach: 4.0 -> 5" "$exe" run "$work/ck_mach.json" --out "$work/ck" --resume
check "refused resume: history untouched" cmp "$work/ck/history_motion.csv" "$work/ck_history.csv"
check "refused resume: case.json untouched" cmp "$work/ck/case.json" "$work/ck_case.json"
python3 - "$work/ck.json" "$work/ck_many.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["flow"].update(alpha_deg=20, flux="steger_warming")
c["geometry"] = {"center_of_gravity": [0.3, 0, -0.035]}
c["dynamics"].update(inertia=0.2, time_step=0.1)
json.dump(c, open(sys.argv[2], "w"))
PY
bad "--resume with other alpha, flux, centre of gravity, inertia, time step" 2 \
  "in 5 keys.*geometry.center_of_gravity.*flow.alpha_deg: 15.0 -> 20.*flow.flux.*dynamics.inertia: 0.1 -> 0.2.*dynamics.time_step: 0.05 -> 0.1" \
  "$exe" run "$work/ck_many.json" --out "$work/ck" --resume
bad "--resume --force" 2 "exclude each other" "$exe" run "$work/ck.json" --out "$work/ck" --resume --force
ck="$work/ck/checkpoint.bin"; cp "$ck" "$work/ck_good.bin"
resume_with() {  # resume_with FORGED: the forged checkpoint in place of the good one
  cp "$1" "$ck"
}
$forge ck-section "$work/ck_good.bin" "$work/ck_empty.bin" run.criterion_cm ""
resume_with "$work/ck_empty.bin"
bad "checkpoint: empty run.criterion_cm" 2 "section 'run.criterion_cm'" "$exe" run "$work/ck.json" --out "$work/ck" --resume
$forge ck-section "$work/ck_good.bin" "$work/ck_short.bin" ale.x_prev "0000000000000000"
resume_with "$work/ck_short.bin"
bad "checkpoint: short ale.x_prev" 2 "section 'ale.x_prev' holds 8 bytes, 0 or" "$exe" run "$work/ck.json" --out "$work/ck" --resume
$forge ck-size "$work/ck_good.bin" "$work/ck_huge.bin" run.q 4611686018427387904
resume_with "$work/ck_huge.bin"
bad "checkpoint: section size 2^62" 2 "section 'run.q' claims 4611686018427387904 bytes" "$exe" run "$work/ck.json" --out "$work/ck" --resume
$forge ck-flip "$work/ck_good.bin" "$work/ck_flip.bin" 5000
resume_with "$work/ck_flip.bin"
bad "checkpoint: one bit flipped" 2 "checksum mismatch" "$exe" run "$work/ck.json" --out "$work/ck" --resume
$forge ck-section "$work/ck_good.bin" "$work/ck_xml.bin" output.series_files.0 \
  "$(printf 'fields_0.vtu"/><DataSet file="/etc/passwd' | od -An -tx1 | tr -d ' \n')"
resume_with "$work/ck_xml.bin"
bad "checkpoint: series file name with XML" 2 "is not a fields_<step>.vtu" "$exe" run "$work/ck.json" --out "$work/ck" --resume
$forge ck-section "$work/ck_good.bin" "$work/ck_bytes.bin" output.history_bytes "ffffff0000000000"
resume_with "$work/ck_bytes.bin"
bad "checkpoint: history length beyond the file" 2 "section 'output.history_bytes'" "$exe" run "$work/ck.json" --out "$work/ck" --resume
check "refused checkpoints: history untouched" cmp "$work/ck/history_motion.csv" "$work/ck_history.csv"
check "refused checkpoints: summary still resumable" grep -q '"status": "interrupted"\|"status": "incomplete"' "$work/ck/summary.json"
resume_with "$work/ck_good.bin"
check "the good checkpoint resumes" "$exe" run "$work/ck.json" --out "$work/ck" --resume

# --- output folders ---
case_file steady "$ftm"
bad "new run of another case into a run's folder" 2 "holds the outputs of another case.*checkpoint.bin" \
  "$exe" run "$work/steady.json" --out "$work/ck"
check "refused folder: its checkpoint kept" test -f "$work/ck/checkpoint.bin"
bad "the same with --force" 0 "replacing the outputs of an earlier run (--force)" "$exe" run "$work/steady.json" --out "$work/ck" --force
check "--force: the other case's checkpoint gone" test ! -e "$work/ck/checkpoint.bin" -a ! -e "$work/ck/history_motion.csv"
bad "the same case again" 0 "replacing the outputs of an earlier run of this case" "$exe" run "$work/steady.json" --out "$work/ck"
# Ctrl-C (here SIGTERM) in the steady start of a new run: no checkpoint or summary of an earlier run is left
# for a --resume to continue.
case_file long "$ftm" '"steady": { "max_iterations": 100000, "residual_orders": 16, "cm_tolerance": 1e-300 }, '"$motion"
sed -i 's/"steady": { "max_iterations": 10 },//' "$work/long.json"
"$exe" run "$work/ck.json" --out "$work/int" >/dev/null 2>&1
"$exe" run "$work/long.json" --out "$work/int" --force >"$work/int.log" 2>&1 &
pid=$!
for _ in $(seq 600); do grep -q "^  it " "$work/int.log" 2>/dev/null && break; sleep 0.1; done
kill -TERM $pid; wait $pid  # (a background job of a script ignores SIGINT; SIGTERM kills the same way)
bad "--resume after Ctrl-C in the steady start" 2 "nothing to resume" "$exe" run "$work/long.json" --out "$work/int" --resume
check "Ctrl-C in the steady start: no old summary" test ! -e "$work/int/summary.json"

# Adaptation: a folder that holds no steady run, and a size field that is not one.
mkdir -p "$work/not_a_run"
bad "adapt: a folder without a steady run" 2 "no case.json (adapt takes the folders of finished steady runs" \
  "$exe" adapt "$work/not_a_run" --cells 1000 --out "$work/adapted"
echo "not a size field" >"$work/field.bin"
cat >"$work/field.json" <<JSON
{ "mesh": { "level": "coarse", "size_field": "field.bin" }, "flow": { "reference_velocity": "freestream" } }
JSON
bad "size field: not a size-field file" 2 'key "mesh.size_field": .*field.bin' "$exe" mesh "$work/field.json" --out "$work/f"
bad "verify: --flux for a check that does not take it" 1 "--flux applies to the consistency and uniqueness checks, not to 'sphere'" \
  "$exe" verify sphere --flux steger_warming
bad "verify: --order for a check that does not take it" 1 "--out and --order apply to the uniqueness check, not to 'consistency'" \
  "$exe" verify consistency --order 1

echo "$passes passed, $fails failed"
table="# What each bad input gets

Generated by \`tests/bad_inputs_test.sh\` (ctest \`bad_inputs\`; \`make bad-inputs-table\` rewrites
this file): each input, the exit code of \`freetrim\` (0 success, 1 failure of the program or
the command line, 2 bad input, 3 failed run, 4 interrupted run) and the first line of its
message. <tmp> is the test's temporary folder, <src> the source tree.

| input | exit | message |
|---|---|---|
$rows"
if [ -n "$table_out" ]; then
  printf '%s' "$table" >"$table_out"
elif ! diff <(printf '%s' "$table") "$src/docs/bad_inputs.md" >"$work/table.diff"; then
  fails=$((fails + 1)); echo "FAIL: docs/bad_inputs.md is not what the program does now (make bad-inputs-table):"; cat "$work/table.diff"
fi
[ "$fails" = 0 ]
