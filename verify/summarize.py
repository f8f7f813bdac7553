#!/usr/bin/env python3
"""The checks table at the end of `make verify`, from the summary.json that `freetrim report`
wrote (the report decides what each check's threshold and measured value are; this only prints).

Exits 1 if any check failed or the summary is missing, so that a failure is not hidden.
With --compare OTHER_FOLDER it also compares every check's measured value with the other run's
(`make verify` twice must give identical numbers) and exits 1 on any difference.
"""
import json
import pathlib
import sys


def load(folder):
    path = pathlib.Path(folder) / "summary.json"
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as e:
        print(f"no summary ({path}: {e})")
        return None


def compare(summary, other_folder):
    other = load(other_folder)
    if other is None:
        return 1
    mine = {c["name"]: c.get("measured") for c in summary["checks"]}
    theirs = {c["name"]: c.get("measured") for c in other["checks"]}
    differ = [n for n in sorted(set(mine) | set(theirs)) if mine.get(n) != theirs.get(n)]
    for n in differ:
        print(f"differs: {n}: {json.dumps(mine.get(n))} here, {json.dumps(theirs.get(n))} in {other_folder}")
    print(f"{len(mine) - len(differ)} of {len(mine)} measured values identical to {other_folder}")
    return 1 if differ else 0


def main(folder, other=None):
    summary = load(folder)
    if summary is None:
        return 1
    for c in summary["checks"]:
        print(f"{c['name']:20s} {'passed' if c['passed'] else 'FAILED':7s} {c.get('threshold', '-')}: {json.dumps(c.get('measured'))}")
    for b in summary.get("benchmarks", []):
        print(f"{b['name']:20s} {'timing':7s} {b['ns_per_cell_stage_1t']} / {b['ns_per_cell_stage_2t']} ns per cell per stage (1 / 2 threads), {b['bytes_per_cell']} B/cell")
    profile_path = pathlib.Path(folder) / "profile.json"
    if profile_path.exists():
        profile = json.loads(profile_path.read_text())
        print(f"profile {profile['profile']}: {profile['total_seconds']} s in all")
    failed = summary.get("checks_failed", 1)
    print(f"{len(summary['checks']) - failed} of {len(summary['checks'])} checks passed; report: {pathlib.Path(folder) / 'index.html'}")
    status = 1 if failed else 0
    if other is not None:
        status = max(status, compare(summary, other))
    return status


if __name__ == "__main__":
    args = sys.argv[1:]
    other = None
    if "--compare" in args:
        i = args.index("--compare")
        if i + 1 >= len(args):
            sys.exit("usage: summarize.py [FOLDER] [--compare OTHER_FOLDER]")
        other = args[i + 1]
        del args[i:i + 2]
    sys.exit(main(args[0] if args else "reports/verify/full", other))
