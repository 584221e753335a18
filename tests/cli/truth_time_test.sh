#!/usr/bin/env bash
# Issue #17 item 4: the map is scored and drawn against the truth at the time the run ended,
# not at end.max_time_s. The default mission with its outfall switched off at 600 s: the survey
# completes well before (about 365 s), so at max_time_s (1800 s) only the seep is left, a field
# the agents never swam in. Checks that report.json says which time it used (the run's end),
# that map_rmse is the RMSE against the plumes at that time (an independent Python evaluation
# of world/pollution.cpp's model over map_estimate.csv) and not at 1800 s, and that map.png's
# truth panel shows the outfall the estimate found.
set -u
swarm=$1 missions=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain truth_time 1 230 $$
swima_work_dir truth_time

sed 's/^\(      spread_m: 0.20 .*\)$/\1\n      stop_s: 600/' "$missions/pond_survey.yaml" >"$work/m.yaml"
grep -q '^      stop_s: 600$' "$work/m.yaml" || { echo "FAIL: could not switch the outfall off"; exit 1; }
"$swarm" run "$work/m.yaml" --quiet --domain "$domain" --out "$work/run" >"$work/run.log" 2>&1 ||
  { echo "FAIL: swarm run"; tail -20 "$work/run.log"; exit 1; }

python3 - "$work/run" "$here" <<'PY'
import csv, json, math, os, sys
out, here = sys.argv[1], sys.argv[2]
sys.path.insert(0, here)
from png_read import read_png

r = json.load(open(os.path.join(out, "report.json")))
s = r["survey"]
end_s, max_s = r["sim_time_s"], 1800.0
print("run ended at %.1f s (%s); truth_time_s %s; map_rmse %.5f nrmse %.4f"
      % (end_s, r["end_reason"], s.get("truth_time_s"), s["map_rmse"], s["map_nrmse"]))
assert end_s < 600, "the run must end while the outfall is on (precondition of this test)"
assert s.get("truth_time_s") == end_s, "report.json must say the truth is taken at the run's end"

# pond_survey.yaml's sources, the outfall with stop_s 600 (world/pollution.cpp's plume model)
sources = [(0.60, 1.25, 1.0, 0.20, 0.0, 600.0), (1.90, 0.40, 0.6, 0.12, 0.0, math.inf)]
def truth(x, y, t):
    return sum(a * math.exp(-((x - sx) ** 2 + (y - sy) ** 2) / (2 * sd * sd))
               for sx, sy, a, sd, on, off in sources if on <= t <= off)
cells = [row for row in csv.DictReader(open(os.path.join(out, "map_estimate.csv")))
         if row["in_region"] == "1"]
def rmse(t):
    return math.sqrt(sum((float(c["mean"]) - truth(float(c["x_m"]), float(c["y_m"]), t)) ** 2
                         for c in cells) / len(cells))
at_end, at_max = rmse(end_s), rmse(max_s)
print("oracle RMSE against the truth at the end %.5f, at max_time_s %.5f" % (at_end, at_max))
assert at_max > 5 * at_end, "the two truths must differ for this test to tell them apart"
assert abs(s["map_rmse"] - at_end) <= 1e-9 * at_end, "map_rmse is not scored at the run's end"

# map.png: three panels (estimate, uncertainty, truth) drawn with one view and, for estimate
# and truth, one colour scale. A good map (NRMSE a few %) looks like its truth; drawn at 1800 s
# the truth panel lacks the outfall the estimate shows, a blob of ~0.4 m across.
w, h, bpp, rows = read_png(os.path.join(out, "map.png"))
pw = w // 3
differ = 0
for y in range(h):
    row = rows[y]
    for x in range(pw):
        a, b = (x * bpp), ((2 * pw + x) * bpp)
        differ += abs(row[a] - row[b]) + abs(row[a + 1] - row[b + 1]) + abs(row[a + 2] - row[b + 2]) > 60
fraction = differ / (pw * h)
print("map.png: %.1f %% of the truth panel's pixels differ from the estimate's" % (100 * fraction))
# measured: 0.4 % with the right truth, 12 % with the truth at 1800 s; 3 % lies between
assert fraction < 0.03, "map.png's truth panel does not look like the estimate"
print("ok")
PY
