#!/usr/bin/env python3
"""The table of `make verify`: each log's last line is the program's JSON result (--json).

Prints one line per check (name, passed, key figures) and exits 1 if any check failed or any log
has no result, so that a failure is not hidden behind the logs.
"""
import json
import pathlib
import sys

FIGURES = {
    "mms": ["observed_order_l2_density"],
    "cone15": ["cp_computed", "cp_exact", "rel_error", "shock_angle_deg"],
    "cone20": ["cp_computed", "cp_exact", "rel_error", "shock_angle_deg"],
    "sphere": ["standoff_over_radius", "standoff_over_radius_billig", "rel_error"],
    "freestream-fixed": ["max_rel_deviation"],
    "bench": ["ns_per_cell_stage_1t", "ns_per_cell_stage_2t", "bytes_per_cell"],
    "freestream-moving": ["max_rel_deviation", "max_rel_deviation_gcl_off", "max_gcl_residual"],
    "gcl": ["max_gcl_residual"],
    "deformation-limit": [],
    "temporal-order": ["observed_order"],
    "consistency": ["free_minus_static_deg", "free_minus_rigid_deg"],
}
# A study passes when every run met the trim criterion; the five note cases must also agree
# within this many degrees.
FIVE_CASE_SPREAD_DEG = 0.05


def result_of(log):
    lines = [l for l in log.read_text().splitlines() if l.strip()]
    try:
        return json.loads(lines[-1])
    except (IndexError, json.JSONDecodeError):
        return None


def main(folder):
    failed = 0
    for log in sorted(pathlib.Path(folder).glob("*.log")):
        r = result_of(log)
        if r is None:
            print(f"{log.stem:18s} NO RESULT (see {log})")
            failed += 1
            continue
        if "study" in r:
            passed = r.get("status") == "complete"
            if r.get("kind") == "cases":
                passed = passed and r.get("trim_spread_deg", 1e9) <= FIVE_CASE_SPREAD_DEG
            detail = f"trim mean {r.get('trim_mean_deg')} deg, spread {r.get('trim_spread_deg')} deg"
            if "richardson" in r:
                g = r["richardson"]
                detail += f", order {g['observed_order']:.3g}, extrapolated {g['alpha_trim_extrapolated_deg']:.4f} deg, GCI {100 * g['gci_fine']:.3g} %"
        elif "table" in r:  # a sweep: passed if every angle converged
            passed = bool(r.get("all_converged"))
            detail = f"trim {r.get('alpha_trim_deg')} deg, {len(r['table'])} angles"
        else:
            passed = bool(r.get("passed"))
            detail = ", ".join(f"{k} {r[k]:.6g}" if isinstance(r[k], (int, float)) else f"{k} {r[k]}"
                               for k in FIGURES.get(r.get("name", ""), []) if k in r)
        failed += not passed
        print(f"{log.stem:18s} {'passed' if passed else 'FAILED'}  {detail}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "reports/verify"))
