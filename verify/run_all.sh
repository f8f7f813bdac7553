#!/usr/bin/env bash
# `make verify` and `make verify QUICK=1`: every verification program and study, each step's
# output in OUT/NAME.log (its last line the program's JSON result), the studies' and sweeps' own
# reports, then OUT/index.html and OUT/summary.json (`freetrim report OUT`) and the checks table.
# Exit 1 if a check failed or a step left no result: a failure is not hidden behind the logs.
#
# Usage: verify/run_all.sh FREETRIM OUT full|quick [fresh]
#   full   the thresholds' levels (medium and fine meshes, runs to trim): hours on 2 cores, as the
#          studies run many free oscillations to trim, so it resumes: a step finished (exit 0) in an earlier
#          call is kept if its record OUT/NAME.step names the same inputs (the binary's and the
#          case files' sha256 and the command line), and the studies keep their finished members
#   quick  coarse meshes and short runs: about 25 minutes on 2 cores (CI runs it); always recomputed
#   fresh  the full profile from nothing: its records, logs, studies and sweep go first
set -uo pipefail
exe=$(realpath "$1"); out=$(realpath -m "$2"); profile="${3:-full}"; fresh="${4:-}"
src=$(cd "$(dirname "$0")/.." && pwd)
case "$profile" in full|quick) ;; *) echo "run_all.sh: profile must be full or quick, not '$profile'" >&2; exit 2 ;; esac
case "$fresh" in ""|fresh) ;; *) echo "run_all.sh: the fourth argument may only be 'fresh', not '$fresh'" >&2; exit 2 ;; esac
mkdir -p "$out"
# Nothing of an earlier call may stand in for this one's results unless its record says it was
# computed from the same inputs: the summary and report always go; the quick profile (and a fresh
# full one) recomputes everything.
rm -f "$out/summary.json" "$out/profile.json" "$out/index.html"
if [ "$profile" = quick ] || [ -n "$fresh" ]; then
  rm -f "$out"/*.log "$out"/*.err "$out"/*.step
  # the steps' own folders (studies and sweeps): each holds the .inputs it was made from
  for d in "$out"/*/; do [ -f "$d/.inputs" ] && rm -rf "$d"; done
fi
# Each mesh is made once in a call (meshgen/generate_mesh.cpp): the steps and the studies' members
# read it from here, the same bits (a fresh folder each call, so a changed mesher is not skipped).
rm -rf "$out/mesh_cache"
export FREETRIM_MESH_CACHE="$out/mesh_cache"
# A log without a record is from a step that did not end (or from before records): it goes.
for f in "$out"/*.log; do [ -e "$f" ] && [ ! -f "${f%.log}.step" ] && rm -f "$f" "${f%.log}.err"; done
cd "$src"
# The inputs every step's result depends on besides its command line (the case files in byte
# order, so that the key does not depend on the locale).
inputs=$({ cat "$exe"; find cases -maxdepth 1 -name '*.json' | LC_ALL=C sort | xargs cat; } | sha256sum | cut -d' ' -f1)
t_start=$(date +%s%N)
# command_text FREETRIM ARGS...: the step's command as a user types it (freetrim for the binary's
# path, paths inside the repository relative to it), for profile.json and docs/verification.md.
command_text() {
  local words=() a
  for a in "$@"; do if [ "$a" = "$exe" ]; then words+=(freetrim); else words+=("${a#"$src"/}"); fi; done
  printf '%s' "${words[*]}"
}
# The distributed check runs on two MPI ranks of one thread each (tests/mpi_run_test.sh's options)
# through $FREETRIM_MPIEXEC (default mpiexec, Open MPI's options); a machine without it (a build
# without MPI) skips it.
launcher=${FREETRIM_MPIEXEC:-mpiexec}
mpi=(env OMP_NUM_THREADS=1 OMPI_MCA_btl_vader_single_copy_mechanism=none "$launcher" --allow-run-as-root
     --oversubscribe --bind-to none -n 2)
distributed_step() {
  if command -v "$launcher" >/dev/null; then step distributed "${mpi[@]}" "$exe" verify distributed --json
  else echo "== distributed: skipped (no $launcher: a build without MPI)"; fi
}
# ms_to_seconds MS: milliseconds as seconds with three decimals (the records' and profile.json's form)
ms_to_seconds() { printf '%d.%03d' $(($1 / 1000)) $(($1 % 1000)); }

# step NAME COMMAND...: run it, stdout to OUT/NAME.log (its last line the JSON result), stderr to
# OUT/NAME.err; its wall time and exit status are kept, and in OUT/NAME.step (lines: inputs key,
# seconds, exit status, when it ended) for the full profile's next call. Its entry of
# profile.json and its milliseconds go to the scratch folder (a step may run in the background).
#
# The quick profile runs its steps two at a time, each on one thread: every program gives the
# same bits on any number of threads (bench's identical_across_threads), and the serial LU-SGS
# sweeps of the steady steps would leave the second core idle. A step named in `alone` (bench:
# it measures speed) waits for the others and runs by itself on every core.
scratch=$(mktemp -d); trap 'rm -rf "$scratch"' EXIT
jobs_max=1; [ "$profile" = quick ] && jobs_max=2
alone=" bench distributed "
kept=(); names=()
run_step() {  # NAME KEY COMMAND...: the step itself (in the foreground or a background job)
  local name=$1 key=$2; shift 2
  local t0; t0=$(date +%s%N)
  "$@" >"$out/$name.log" 2>"$out/$name.err"
  local rc=$?
  local ms=$(( ($(date +%s%N) - t0) / 1000000 ))
  local seconds; seconds=$(ms_to_seconds "$ms")
  echo "$ms" >"$scratch/$name.ms"
  echo "{\"name\": \"$name\", \"command\": \"$(command_text "$@")\", \"seconds\": $seconds, \"exit\": $rc}" >"$scratch/$name.entry"
  printf '%s\n%s\n%d\n%s\n' "$key" "$seconds" "$rc" "$(date -u +%Y-%m-%dT%H:%M:%SZ)" >"$out/$name.step.tmp" &&
    mv "$out/$name.step.tmp" "$out/$name.step"
  # what it printed, in one piece beside the other job's
  { echo "== $name: $*"
    grep -E "PASSED|FAILED|^trim angle|^Richardson|wrote" "$out/$name.log" | tail -n 2 | sed 's/^/   /'
    printf '   (%s s, exit %d)\n' "$seconds" "$rc"; } >"$scratch/$name.console"
  cat "$scratch/$name.console"
}
step() {
  local name=$1; shift
  names+=("$name")
  local key; key=$(printf '%s\n' "$inputs" "$*" | sha256sum | cut -d' ' -f1)
  local record="$out/$name.step" rec=()
  [ -f "$record" ] && mapfile -t rec <"$record"  # key, seconds, exit status, end time
  if [ "$profile" = full ] && [ "${#rec[@]}" = 4 ] && [ "${rec[0]}" = "$key" ] && [ "${rec[2]}" = 0 ] &&
     [ -s "$out/$name.log" ]; then
    echo "== $name: kept, finished in an earlier call on ${rec[3]} in ${rec[1]} s"
    echo "{\"name\": \"$name\", \"command\": \"$(command_text "$@")\", \"seconds\": ${rec[1]}, \"exit\": 0, \"kept_from\": \"${rec[3]}\"}" >"$scratch/$name.entry"
    echo $((10#${rec[1]/./})) >"$scratch/$name.ms"
    kept+=("$name")
    return
  fi
  rm -f "$record"
  # A step's own folder (--out DIR: a study or sweep, which resume their finished members) is kept
  # only if it was made from the same inputs (its .inputs file); else it starts empty.
  local dir="" prev=""
  for a in "$@"; do [ "$prev" = --out ] && dir=$a; prev=$a; done
  if [ -n "$dir" ] && [ "$(cat "$dir/.inputs" 2>/dev/null)" != "$inputs" ]; then
    rm -rf "$dir"; mkdir -p "$dir"; echo "$inputs" >"$dir/.inputs"
  fi
  if [ "$jobs_max" = 1 ]; then
    run_step "$name" "$key" "$@"
  elif [[ "$alone" == *" $name "* ]]; then
    wait
    run_step "$name" "$key" "$@"
  else
    while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do wait -n; done
    OMP_NUM_THREADS=1 run_step "$name" "$key" "$@" &
  fi
}

if [ "$profile" = full ]; then
  description="The thresholds' levels: MMS on four cube meshes, cones on coarse/medium/fine, the sphere, \
moving-mesh checks on the medium capsule (1000 steps), the consistency check on the coarse, medium and fine \
meshes (on the fine one also with Steger-Warming's flux), frame invariance (coarse) and uniqueness (coarse and medium) at 24 deg, the trim solver against three steady angles (coarse and medium), the distributed solver on two MPI ranks against one process (coarse), free against forced pitch damping at four reduced frequencies (coarse), steady flows to 10 orders from 15 to 30 deg \
(coarse and medium), the five note cases, the note's method as written (case 3 on the medium mesh, the five cases on the coarse one, with and without the positivity fallback) and the ablation from it, the initial-angle and mesh-sensitivity studies run to trim, the static mesh study on four \
shoulder-resolved levels by CGAL (without and with a band on the bow shock) and on four by Gmsh, and whether the CGAL and Gmsh families agree within their GCIs, a mesh adapted to the first level's flows against each CGAL family's finest level's trim, the static trim under eight discretisation choices; the robustness sweep (medium capsule, impulsive starts) is also the force-measuring sweep."
  verify/mesh_levels.sh "$exe" "$out/mesh_levels" >"$out/mesh_levels.txt" 2>&1
  step mms               "$exe" verify mms --json
  step freestream_fixed  "$exe" verify freestream-fixed --json
  step cone15            "$exe" verify cone15 --json
  step cone20            "$exe" verify cone20 --json
  step sphere            "$exe" verify sphere --json
  step bench             "$exe" bench --json
  distributed_step
  step robustness        "$exe" sweep cases/capsule_medium.json --alpha 0:5:40 --impulsive --json --out "$out/robustness"
  step freestream_moving "$exe" verify freestream-moving --json
  step gcl               "$exe" verify gcl --level coarse --json
  step deformation_limit "$exe" verify deformation-limit --json
  step temporal_order    "$exe" verify temporal-order --json
  step consistency_coarse "$exe" verify consistency --level coarse --json
  step consistency       "$exe" verify consistency --json
  step consistency_fine  "$exe" verify consistency --level fine --json
  # The fine mesh with another flux: van Leer's has two steady branches near trim there (docs/findings).
  step consistency_fine_steger_warming "$exe" verify consistency --level fine --flux steger_warming --json
  step frame_invariance  "$exe" verify frame-invariance --json
  step uniqueness        "$exe" verify uniqueness --out "$out/uniqueness_flows" --json
  step uniqueness_medium "$exe" verify uniqueness --level medium --out "$out/uniqueness_medium_flows" --json
  step trim_solver       "$exe" verify trim-solver --json
  step trim_solver_medium "$exe" verify trim-solver --level medium --json
  # Free and forced oscillations at four reduced frequencies (coarse): the pitch-damping sums agree.
  step pitch_damping     "$exe" verify pitch-damping --json
  step steady_machine_level        "$exe" sweep cases/steady_machine_level.json --alpha 15:3:30 --impulsive --json --out "$out/steady_machine_level"
  step steady_machine_level_medium "$exe" sweep cases/steady_machine_level.json --level medium --alpha 15:3:30 --impulsive --json --out "$out/steady_machine_level_medium"
  step five_cases        "$exe" study cases/study_five_cases.json --out "$out/five_cases" --json
  step mesh_sensitivity  "$exe" study cases/study_mesh_sensitivity.json --out "$out/mesh_sensitivity" --json
  # Four levels that resolve the shoulder, three steady angles each, the longest step: one thread
  # per run, two runs at once (the LU-SGS sweeps are serial).
  step mesh_resolved     "$exe" study cases/study_mesh_resolved.json --out "$out/mesh_resolved" --parallel 2 --json
  # The same levels with a band of small cells on the bow shock (placed by Billig's correlation):
  # what resolving the shock ahead of the heat shield does to each level's trim and to the extrapolation.
  step mesh_shock_band   "$exe" study cases/study_mesh_shock_band.json --out "$out/mesh_shock_band" --parallel 2 --json
  # The same levels' trims from note case 3's free oscillation (the local epsilon as above).
  step mesh_resolved_free "$exe" study cases/study_mesh_resolved_free.json --out "$out/mesh_resolved_free" --json
  # A second, independent family meshed by Gmsh, and whether the two families' extrapolated trims
  # agree within their GCIs.
  step mesh_gmsh         "$exe" study cases/study_mesh_gmsh.json --out "$out/mesh_gmsh" --parallel 2 --json
  step mesh_families     "$exe" verify mesh-families --studies "$out/mesh_resolved" "$out/mesh_gmsh" --json
  # A mesh adapted to the three flows of r1, the second shoulder-resolved level (350,000 cells, under
  # half of the finest level's), its static trim, and whether that reaches the finest uniform level's trim.
  r1="$out/mesh_resolved/steady_machine_level_r1_alpha"
  step adapt             "$exe" adapt "${r1}23" "${r1}24.5" "${r1}26" --cells 350000 --out "$out/adapt" --json
  step adapt_trim        "$exe" study "$out/adapt/study.json" --out "$out/adapt_trim" --parallel 2 --json
  step adaptation        "$exe" verify adaptation --studies "$out/mesh_resolved" "$out/adapt_trim" --json
  # The same adapted mesh against the finest level that resolves the bow shock too (the adaptation
  # refines the shock; the uniform family above does not): whether the verdict depends on the reference.
  step adaptation_shock_band "$exe" verify adaptation --studies "$out/mesh_shock_band" "$out/adapt_trim" --json
  # The trim under each discretisation choice on one mesh: the uncertainty table's rows.
  step discretisation    "$exe" study cases/study_discretisation.json --out "$out/discretisation" --parallel 2 --json
  # The note's method as the note writes it (cases/note_method_case*.json): case 3 on the medium
  # mesh and the five cases on the coarse one; the same five with the positivity fallback, the
  # least the method needs to run; and what each departure from the note buys, one at a time, from
  # the note's method and from the note's method with the fallback (coarse).
  step note_method_medium "$exe" study cases/study_note_method_medium.json --out "$out/note_method_medium" --json
  step note_method_coarse "$exe" study cases/study_note_method_coarse.json --out "$out/note_method_coarse" --parallel 2 --json
  step note_method_admissible_coarse "$exe" study cases/study_note_method_admissible_coarse.json --out "$out/note_method_admissible_coarse" --parallel 2 --json
  step ablation_note     "$exe" study cases/study_ablation_note.json --out "$out/ablation_note" --parallel 2 --json
  step ablation          "$exe" study cases/study_ablation.json --out "$out/ablation" --parallel 2 --json
  # Eight members of about equal length: two at a time on one thread each (the same bits as on
  # two threads), so the serial LU-SGS sweeps leave no core idle. The other studies' last member
  # would run alone on one thread.
  step initial_angles    "$exe" study cases/study_initial_angles.json --out "$out/initial_angles" --parallel 2 --json
else
  description="Coarse meshes and short runs: MMS on the coarse cube sequence, the cones on the coarse mesh \
(3 % bound), the robustness check at 40 deg, the hardest start (at 0 deg the coarse mesh's flow does not settle), moving-mesh checks over 100 steps (their GCL residual is \
the gcl check's), temporal order from three step sizes, the five note cases and three initial angles for 6 \
time steps each from a 200-iteration start, the distributed solver on two MPI ranks against one process (coarse, note case 3 to trim), frame invariance and uniqueness at 24 deg, the trim solver against three steady angles (no free-oscillation trims: those, the \
sphere, the consistency check and the mesh study are in the full profile)."
  # Longest first (uniqueness and frame_invariance: serial LU-SGS solves to 10 orders), so that
  # the two at a time end together; bench alone, first.
  step bench             "$exe" bench --level coarse --repeats 2 --json
  distributed_step
  step uniqueness        "$exe" verify uniqueness --out "$out/uniqueness_flows" --json
  step frame_invariance  "$exe" verify frame-invariance --json
  step trim_solver       "$exe" verify trim-solver --json
  step cone20            "$exe" verify cone20 --level coarse --json
  step mms               "$exe" verify mms --level coarse --json
  step robustness        "$exe" sweep cases/capsule_robustness_coarse.json --alpha 40:1:40 --impulsive --json --out "$out/robustness"
  step cone15            "$exe" verify cone15 --level coarse --json
  step freestream_moving "$exe" verify freestream-moving --level coarse --steps 100 --json
  step temporal_order    "$exe" verify temporal-order --level coarse --steps 3 --json
  step five_cases        "$exe" study cases/study_five_cases_quick.json --out "$out/five_cases" --json
  step initial_angles    "$exe" study cases/study_initial_angles_quick.json --out "$out/initial_angles" --json
  step freestream_fixed  "$exe" verify freestream-fixed --level coarse --steps 100 --json
  step deformation_limit "$exe" verify deformation-limit --level coarse --json
fi

wait  # (the quick profile's last steps)
# The speed guard's history: this call's bench figures, if it measured them (not kept from an
# earlier call), one line appended to OUT/bench_history.jsonl, which the report compares with the
# last earlier line of the same machine (app/report/bench_history.hpp).
case " ${kept[*]} " in
  *" bench "*) ;;
  *) python3 - "$out/bench.log" "$out/bench_history.jsonl" "$("$exe" --version 2>/dev/null | sed -n 's/^commit //p')" <<'PY' || echo "run_all.sh: the bench's figures were not added to the history" >&2
import datetime, json, os, sys
log, history, commit = sys.argv[1], sys.argv[2], sys.argv[3] or "unknown"
lines = [l for l in open(log) if l.strip()] if os.path.exists(log) else []
bench = json.loads(lines[-1]) if lines else None
if isinstance(bench, dict) and bench.get("name") == "bench":
    ended = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    with open(history, "a") as f:
        f.write(json.dumps({"ended": ended, "commit": commit, "bench": bench}) + "\n")
PY
  ;;
esac
# The steps' entries and times in the order they are listed (not the order they ended).
steps=(); steps_ms=0
for n in "${names[@]}"; do
  steps+=("$(cat "$scratch/$n.entry" 2>/dev/null || echo "{\"name\": \"$n\", \"exit\": -1}")")
  steps_ms=$((steps_ms + $(cat "$scratch/$n.ms" 2>/dev/null || echo 0)))
done
for d in "$out"/*/; do
  if [ -f "$d/study.json" ] || [ -f "$d/sweep_summary.json" ]; then "$exe" report "$d" >/dev/null || echo "report of $d failed"; fi
done
# Only this call's steps speak in the report: the logs and records of any other name go.
for f in "$out"/*.step; do
  [ -e "$f" ] || continue
  n=$(basename "$f" .step)
  case " ${names[*]} " in *" $n "*) ;; *) rm -f "$f" "$out/$n.log" "$out/$n.err" ;; esac
done
total_ms=$(( ($(date +%s%N) - t_start) / 1000000 ))
if [ ${#kept[@]} -gt 0 ]; then
  description="$description Kept from earlier calls (the same inputs; their seconds are those calls'): ${kept[*]}."
fi
{
  # The commit the binary was built from (freetrim --version), so that a published record names
  # what was verified, not the state of the tree when it is published.
  built_from=$("$exe" --version 2>/dev/null | sed -n 's/^commit //p')
  echo "{\"profile\": \"$profile\", \"commit\": \"${built_from:-unknown}\", \"description\": \"$description\","
  # steps_seconds: the steps' own times, this call's or, for a kept step, the call's that ran it.
  echo " \"total_seconds\": $((total_ms / 1000)), \"steps_seconds\": $(ms_to_seconds "$steps_ms"), \"steps_kept\": ${#kept[@]}, \"steps\": ["
  (IFS=,; echo "  ${steps[*]}")
  echo "]}"
} >"$out/profile.json"
"$exe" report "$out" || { echo "run_all.sh: the report of $out failed" >&2; exit 1; }
# The report and the studies' and sweeps' own reports as a browser shows them: every picture and
# video must load (tests/report_browser_check.py; exit 77 and a note where Chromium is missing).
pages=("$out")
for d in "$out"/*/; do [ -f "$d/index.html" ] && pages+=("${d%/}"); done
browser=0
python3 "$src/tests/report_browser_check.py" "${pages[@]}" || browser=$?
python3 verify/summarize.py "$out"; summary=$?
[ "$summary" = 0 ] || exit "$summary"
if [ "$browser" != 0 ] && [ "$browser" != 77 ]; then
  echo "run_all.sh: pages of the report did not load whole in the browser (BROKEN lines above)" >&2; exit 1
fi
