#!/usr/bin/env python3
"""The checks table at the end of `make verify`, from the summary.json that `freetrim report`
wrote (the report decides what each check's threshold and measured value are; this only prints).

Exits 1 if any check failed or the summary is missing, so that a failure is not hidden.
"""
import json
import pathlib
import sys


def main(folder):
    path = pathlib.Path(folder) / "summary.json"
    try:
        summary = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as e:
        print(f"no summary ({path}: {e})")
        return 1
    for c in summary["checks"]:
        print(f"{c['name']:20s} {'passed' if c['passed'] else 'FAILED':7s} {c.get('threshold', '-')}: {json.dumps(c.get('measured'))}")
    for b in summary.get("benchmarks", []):
        print(f"{b['name']:20s} {'timing':7s} {b['ns_per_cell_stage_1t']} / {b['ns_per_cell_stage_2t']} ns per cell per stage (1 / 2 threads), {b['bytes_per_cell']} B/cell")
    profile = pathlib.Path(folder) / "profile.json"
    if profile.exists():
        print(f"profile {json.loads(profile.read_text())['profile']}: {json.loads(profile.read_text())['total_seconds']} s in all")
    failed = summary.get("checks_failed", 1)
    print(f"{len(summary['checks']) - failed} of {len(summary['checks'])} checks passed; report: {pathlib.Path(folder) / 'index.html'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "reports/verify"))
