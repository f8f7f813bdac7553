#!/usr/bin/env python3
"""The verification figures users read, written from measurements, never typed.

docs/verification.json is the small committed record of the last published `make verify` (its
summary.json and profile.json) and of the main job (`make run`'s summary.json). From it this
script writes docs/verification.md (every check: what it checks, threshold, measured value,
result, command, time) and the table between the markers in README.md.

  verify/publish.py --from reports/verify/full [--run reports/runs/main]
        record a finished `make verify` (and the main job) in docs/verification.json, then write
  verify/publish.py            write docs/verification.md and the README's table from the record
  verify/publish.py --check    exit 1 if either differs from what the record gives (a test runs it)
"""
import argparse
import datetime
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
BEGIN = "<!-- verification table: written by verify/publish.py from docs/verification.json; do not edit -->"
END = "<!-- end of verification table -->"

# What each check establishes, in a line (the threshold and the measured value come from the run).
WHAT = {
    "mms": "order of accuracy with a manufactured solution (perturbed tetrahedral cubes)",
    "freestream_fixed": "a uniform stream stays uniform on the capsule mesh",
    "cone15": "surface Cp on a 15 deg sharp cone at Mach 4 against Taylor-Maccoll",
    "cone20": "surface Cp on a 20 deg sharp cone at Mach 4 against Taylor-Maccoll",
    "sphere": "bow-shock stand-off of a sphere at Mach 4 against Billig's correlation",
    "robustness": "steady capsule flows from impulsive starts converge at every angle",
    "freestream_moving": "a uniform stream on moving meshes (rotation, springs, non-rigid), GCL on and off",
    "gcl": "the discrete geometric conservation law on the moving capsule mesh",
    "deformation_limit": "largest body rotation each spring model takes without inverting a cell",
    "temporal_order": "observed order in time of the dual-time scheme under prescribed pitching",
    "consistency": "free-oscillation trim against the rigid-mesh free run and the static sweep",
    "frame_invariance": "one steady flow with the stream turned and with the mesh turned: the same to round-off",
    "uniqueness": "one steady flow at an angle near trim from four starts (free stream, 2 deg either side, a free run)",
    "distributed": "two MPI ranks against one process: the residual, a converged steady Cm and note case 3's trim",
    "trim_solver": "the trim solver's angle against the static trim of three steady angles around it, and its cost",
    "trim_solver_medium": "the trim solver against three steady angles, and its cost (medium)",
    "pitch_damping": "the pitch-damping sum from free and forced oscillations at reduced frequencies 0.02-0.2",
    "steady_machine_level": "steady flows from 15 to 30 deg reach 10 orders with the limiter live (coarse)",
    "steady_machine_level_medium": "steady flows from 15 to 30 deg reach 10 orders with the limiter live (medium)",
    "five_cases": "the note's five damping/inertia cases give the same trim",
    "mesh_sensitivity": "free-oscillation trim on the three named mesh levels, Richardson extrapolation and GCI",
    "mesh_resolved": "static trim on four shoulder-resolved mesh levels (ratio 1.3), Richardson extrapolation and GCI",
    "mesh_shock_band": "static trim on the shoulder-resolved levels with a band on the bow shock, Richardson extrapolation and GCI",
    "mesh_resolved_free": "free-oscillation trim on the four shoulder-resolved mesh levels, Richardson extrapolation and GCI",
    "initial_angles": "the trim does not depend on the initial angle",
}


def what(name):
    """The line for a check, whether it is named by its log (cone15) or its program (temporal-order)."""
    return WHAT.get(name.replace("-", "_"), "-")


def read_json(path):
    try:
        return json.loads(pathlib.Path(path).read_text())
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"publish.py: cannot read {path}: {e}")


def git(*args):
    try:
        return subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return ""


def record(verify_dir, run_dir):
    """docs/verification.json from a make verify folder (and a run folder)."""
    verify_dir = pathlib.Path(verify_dir)
    summary = read_json(verify_dir / "summary.json")
    profile = read_json(verify_dir / "profile.json")
    steps = {s["name"]: s for s in profile.get("steps", [])}
    checks = []
    for c in summary["checks"]:
        s = steps.get(c["name"], {})
        checks.append({"name": c["name"], "passed": c["passed"], "threshold": c.get("threshold"),
                       "measured": c.get("measured"), "command": s.get("command"), "seconds": s.get("seconds")})
    # The binary's own record of its commit (run_all.sh asks `freetrim --version`); the tree's
    # state now only for a profile.json from before that record.
    commit = profile.get("commit")
    if commit and commit != "unknown":
        commit = commit[:12] + commit[40:]
    else:
        commit = git("rev-parse", "--short=12", "HEAD") or "unknown"
        if git("status", "--porcelain", "--untracked-files=no"):
            commit += " (with local changes)"
    rec = {
        "profile": profile.get("profile"),
        "description": profile.get("description"),
        "date": datetime.datetime.fromtimestamp((verify_dir / "summary.json").stat().st_mtime, datetime.timezone.utc).strftime("%Y-%m-%d"),
        "commit": commit,
        "total_seconds": profile.get("total_seconds"),
        "steps_seconds": profile.get("steps_seconds"),
        "steps_kept": profile.get("steps_kept"),
        "checks": checks,
        "benchmarks": [dict(b, command=steps.get("bench", {}).get("command")) for b in summary.get("benchmarks", [])],
    }
    if run_dir:
        run = read_json(pathlib.Path(run_dir) / "summary.json")
        keep = ("case", "status", "alpha_trim_deg", "criterion_met", "steps", "physical_time", "cells")
        motion = run.get("motion", {})
        rec["main_job"] = {k: run[k] for k in keep if k in run}
        rec["main_job"].update({
            "trim_criterion": motion.get("trim_criterion"), "stopped_by": motion.get("stopped_by"),
            "band_deg": motion.get("alpha_band_deg"), "mesh_seconds": run.get("mesh", {}).get("seconds"),
            "steady_seconds": run.get("steady", {}).get("seconds"), "motion_seconds": motion.get("wall_seconds")})
    return rec


def number(x):
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return f"{x:,}" if abs(x) >= 10000 else str(x)
    if isinstance(x, float):
        return f"{x:.4g}"
    return str(x)


def measured_text(m):
    """A measured value as a short phrase: numbers to 4 digits, lists joined by ' / '."""
    if m is None:
        return "-"
    if isinstance(m, list):
        return " / ".join(measured_text(x) for x in m)
    if isinstance(m, dict):
        return ", ".join(f"{k} {measured_text(v)}" for k, v in m.items())
    return number(m)


def duration(seconds):
    if seconds is None:
        return "-"
    s = int(round(float(seconds)))
    if s >= 3600:
        return f"{s // 3600} h {s % 3600 // 60} min"
    if s >= 60:
        return f"{s // 60} min {s % 60} s"
    return f"{s} s"


def cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def profile_line(rec):
    n = len(rec["checks"])
    passed = sum(c["passed"] for c in rec["checks"])
    command = "make verify" if rec["profile"] == "full" else "make verify QUICK=1"
    kept = f", {rec['steps_kept']} steps kept from earlier calls" if rec.get("steps_kept") else ""
    return (f"`{command}` ({rec['profile']} profile) at commit `{rec['commit']}` on {rec['date']}: "
            f"**{passed} of {n} checks passed**, {duration(rec['total_seconds'])} on 2 cores{kept}.")


def readme_table(rec):
    lines = [profile_line(rec), "", "| check | what it checks | threshold | measured | result |", "|---|---|---|---|---|"]
    for c in rec["checks"]:
        lines.append(f"| {c['name']} | {what(c['name'])} | {cell(c['threshold'] or '-')} | "
                     f"{cell(measured_text(c['measured']))} | {'passed' if c['passed'] else '**FAILED**'} |")
    for b in rec.get("benchmarks", []):
        lines.append(f"| speed (bench) | residual + stage cost per cell ({cell(b.get('targets', '-'))}) | measured, not checked | "
                     f"{number(b['ns_per_cell_stage_1t'])} / {number(b['ns_per_cell_stage_2t'])} ns per cell and stage "
                     f"(1 / 2 threads), {number(b['bytes_per_cell'])} B/cell | timing |")
    job = rec.get("main_job")
    if job:
        trim = job.get("alpha_trim_deg")
        how = {"band": "the settling band", "eq13": "eq. 13"}.get(job.get("trim_criterion"), job.get("trim_criterion") or "-")
        decided = f"trim criterion met ({how})" if job.get("criterion_met") else f"stopped by {job.get('stopped_by') or '-'}, no trim"
        band = f", alpha within {number(job['band_deg'])} deg over the band's time" if job.get("band_deg") is not None else ""
        parts = [job.get(k) for k in ("mesh_seconds", "steady_seconds", "motion_seconds")]
        total = sum(x for x in parts if x is not None)
        per_step = f", {job['motion_seconds'] / job['steps']:.2f} s a step" if job.get("motion_seconds") and job.get("steps") else ""
        lines += ["", f"Main job (`make run`: {job.get('case', '-')}, {number(job.get('cells', '-'))} cells): "
                      f"**alpha_trim = {f'{trim:.4f}' if trim is not None else '-'} deg**, {decided}{band}, after "
                      f"{job.get('steps', '-')} steps (t = {number(job.get('physical_time', '-'))} D/U_ref); "
                      f"{duration(total)} (mesh {duration(parts[0])}, steady start {duration(parts[1])}, "
                      f"motion {duration(parts[2])}{per_step})."]
    return "\n".join(lines)


def verification_md(rec):
    out = ["# Verification", "",
           "Written by `verify/publish.py` from `docs/verification.json`, the record of the last published",
           "`make verify`; do not edit by hand. Rerun the suite and `verify/publish.py --from reports/verify/full`",
           "(or `reports/verify/quick`) to renew it. What each program does is in `freetrim verify --help`;",
           "the full profile's steps are listed in `verify/run_all.sh`.", "",
           profile_line(rec), "", f"Profile: {rec.get('description') or '-'}", ""]
    for c in rec["checks"]:
        out += [f"## {c['name']}", "",
                f"- checks: {what(c['name'])}",
                f"- threshold: {c['threshold'] or '-'}",
                f"- measured: {measured_text(c['measured'])}",
                f"- result: {'passed' if c['passed'] else 'FAILED'}",
                f"- command: `{c['command'] or '-'}`" + (f" ({duration(c['seconds'])})" if c.get("seconds") is not None else ""),
                ""]
    for b in rec.get("benchmarks", []):
        out += ["## bench (timing, not a check)", "",
                f"- {number(b['ns_per_cell_stage_1t'])} / {number(b['ns_per_cell_stage_2t'])} ns per cell and Runge-Kutta "
                f"stage on 1 / 2 threads, {number(b['bytes_per_cell'])} bytes per cell",
                f"- targets: {b.get('targets', '-')}",
                f"- command: `{b.get('command') or '-'}`", ""]
    return "\n".join(out).rstrip() + "\n"


def with_table(readme, table):
    if readme.count(BEGIN) != 1 or readme.count(END) != 1:
        sys.exit("publish.py: README.md must hold the verification table's two markers once each")
    head, rest = readme.split(BEGIN)
    _, tail = rest.split(END)
    return f"{head}{BEGIN}\n{table}\n{END}{tail}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--from", dest="source", help="a make verify output folder to record")
    ap.add_argument("--run", help="the main job's run folder to record with it")
    ap.add_argument("--check", action="store_true", help="only compare; exit 1 on a difference")
    ap.add_argument("--root", default=str(ROOT), help=argparse.SUPPRESS)  # the tests' planted copies
    a = ap.parse_args()
    root = pathlib.Path(a.root)
    rec_path, md_path, readme_path = root / "docs/verification.json", root / "docs/verification.md", root / "README.md"
    if a.source:
        rec = record(a.source, a.run)
        rec_path.write_text(json.dumps(rec, indent=1) + "\n")
        print(f"recorded {a.source}{' and ' + a.run if a.run else ''} in {rec_path}")
    rec = read_json(rec_path)
    want = {md_path: verification_md(rec), readme_path: with_table(readme_path.read_text(), readme_table(rec))}
    stale = [p for p, text in want.items() if not p.exists() or p.read_text() != text]
    if a.check:
        for p in stale:
            print(f"{p.relative_to(root)} differs from what verify/publish.py writes from docs/verification.json")
        return 1 if stale else 0
    for p in stale:
        p.write_text(want[p])
        print(f"wrote {p.relative_to(root)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
