#!/usr/bin/env bash
# Mesh the reference capsule at every level and tabulate counts, quality, fit, time and memory
# (the figures of the mesh-sensitivity study's meshes). Usage: mesh_levels.sh FREETRIM OUTDIR
set -euo pipefail
exe="$1"; out="$2"
src=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
for level in coarse medium fine; do
  /usr/bin/time -f "%e %M" -o "$out/$level.time" \
    "$exe" mesh "$src/cases/note_case3.json" --level "$level" --out "$out/$level" --json \
    | tail -n 1 >"$out/$level.json"
done
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
rows = []
print(f"{'level':8} {'nodes':>7} {'cells':>8} {'body f':>7} {'min dih':>8} {'max dih':>8} "
      f"{'min rr':>7} {'body err':>9} {'vol err %':>9} {'mesh s':>7} {'peak MiB':>8}")
for level in ("coarse", "medium", "fine"):
    d = json.load(open(f"{out}/{level}.json"))
    wall, rss_kb = open(f"{out}/{level}.time").read().split()
    verr = 100 * (d["fluid_volume_mesh"] / d["fluid_volume_exact"] - 1)
    print(f"{level:8} {d['nodes']:7d} {d['cells']:8d} {d['body_faces']:7d} {d['min_dihedral_deg']:8.2f} "
          f"{d['max_dihedral_deg']:8.2f} {d['min_radius_ratio']:7.3f} {d['max_body_vertex_error']:9.2e} "
          f"{verr:9.3f} {float(wall):7.1f} {int(rss_kb)/1024:8.0f}")
    rows.append({"level": level, **d, "wall_seconds": float(wall), "peak_rss_mib": int(rss_kb) / 1024})
json.dump(rows, open(f"{out}/summary.json", "w"), indent=2)
PY
