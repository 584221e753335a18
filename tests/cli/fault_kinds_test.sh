#!/usr/bin/env bash
# One run of the default mission per fault kind, each hitting agent 2 at 100 s (issue #8): the
# mission still ends with a correct report (survey complete, the fault applied, every sample
# the agents sent received), the survey covers >= 90 %, and the fault left its trace.
# (server_crash has its own test: resume_test.sh.)
set -u
swarm=$1 missions=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
domain=$(( ($$ % 40) + 20 ))
fail=0
run() {  # name fault
  "$swarm" run "$missions/pond_survey.yaml" --quiet --domain $domain --out "$tmp/$1" --fault "$2" \
    || { echo "FAIL $1: swarm run exited $?"; fail=1; }
}
run brownout         "brownout:2,duration_s=2@100"
run wire_burnout     "wire_burnout:2,tail=2@100"
run firmware_hang    "firmware_hang:2,duration_s=20@100"
run tracker_dropout  "tracker_dropout:2,duration_s=20@100"
run dds_loss         "dds_loss:2,duration_s=20,loss_fraction=1@100"
run dds_delay        "dds_delay:2,delay_s=1,duration_s=30@100"
run kill             "kill:2@100"
python3 - "$tmp" <<'PY' || fail=1
import csv, json, math, os, sys
root = sys.argv[1]
bad = []
for kind in ["brownout", "wire_burnout", "firmware_hang", "tracker_dropout", "dds_loss",
             "dds_delay", "kill"]:
    path = os.path.join(root, kind, "report.json")
    if not os.path.exists(path):
        bad.append(kind + ": no report.json"); continue
    r = json.load(open(path)); s = r["survey"]; d = r["dds"]; a2 = r["agents"][2]
    steps = round(r["sim_time_s"] / 0.1)
    print("%-16s end %-16s at %6.1f s  coverage %.3f  lost %d  replans %d  samples %d/%d  "
          "agent 2: %s, %d brown-outs" % (kind, r["end_reason"], r["sim_time_s"],
          s["coverage_fraction"], s["agents_lost"], s["replans"], d["samples_received"],
          d["samples_sent"], a2["firmware_state"], a2["brownouts"]))
    def check(ok, what):
        if not ok: bad.append("%s: %s" % (kind, what))
    check(r["end_reason"] == "survey_complete", "end_reason " + r["end_reason"])
    check(r["faults_applied"] == 1, "faults_applied %d" % r["faults_applied"])
    check(d["samples_received"] == d["samples_sent"], "samples lost")
    check(s["coverage_fraction"] >= 0.90, "coverage %.3f" % s["coverage_fraction"])
    check(len(s["source_errors_m"]) == 2 and all(e <= 0.15 for e in s["source_errors_m"]),
          "source errors %s" % s["source_errors_m"])
    with open(os.path.join(root, kind, "telemetry.csv")) as f:
        check(all(math.isfinite(float(row["psi_d_rad"])) for row in csv.DictReader(f)),
              "a non-finite psi_d in telemetry.csv")
    # the fault's own trace
    if kind == "brownout":
        check(a2["brownouts"] >= 1, "agent 2 never browned out")
    if kind in ("firmware_hang", "dds_loss", "kill", "brownout"):
        check(s["agents_lost"] >= 1 and s["replans"] >= 1, "the server never lost agent 2")
    if kind == "kill":
        check(a2["firmware_state"] == "off", "agent 2 is " + a2["firmware_state"])
        check(a2["final_state"] == "lost", "agent 2 ended " + a2["final_state"])
    if kind == "tracker_dropout":
        check(d["tracker_sent"] < 8 * steps - 150, "tracker poses not dropped (%d of %d)"
              % (d["tracker_sent"], 8 * steps))
    if kind == "dds_loss":
        check(d["telemetry_sent"] < 8 * steps - 150, "telemetry not lost")
for b in bad: print("FAIL", b)
sys.exit(1 if bad else 0)
PY
exit $fail
