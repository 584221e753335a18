#!/usr/bin/env bash
# swarm experiment: the JSON shape, the CSV output and the exit codes for bad input.
set -u
swarm="$1"
fail=0
check() {  # check NAME EXPECTED_RC CMD...
  local name=$1 want=$2; shift 2
  local out rc
  out=$("$@" 2>&1); rc=$?
  if [[ $rc -ne $want ]]; then echo "FAIL $name: rc=$rc want $want: $out"; fail=1; else echo "ok   $name"; fi
}
check unknown-experiment 2 "$swarm" experiment no-such-thing
check negative-capacity 2 "$swarm" experiment heading-hold --capacity-mah -3
check non-numeric-seed 2 "$swarm" experiment heading-hold --seed abc
check unknown-flag 2 "$swarm" experiment heading-hold --bogus
check no-subcommand 2 "$swarm"
check help 0 "$swarm" experiment --help

tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
json=$("$swarm" experiment turn-left --seed 4 --json --out "$tmp") || { echo "FAIL run"; exit 1; }
python3 - "$json" <<'PY' || fail=1
import json, sys
j = json.loads(sys.argv[1])
assert j["experiment"] == "turn-left" and j["seed"] == 4, j
assert j["sim"]["turn_rate_deg_s"] > 0, j["sim"]
assert "turn_rate_deg_s" in j["paper"]
print("ok   json-shape")
PY
csv="$tmp/turn-left_seed4.csv"
head -1 "$csv" | grep -q '^t_s,x_m,y_m,psi_rad,psi_hat_rad,psi_d_rad,u1,u2,battery_v,soc,firmware_state$' \
  && echo "ok   csv-header" || { echo "FAIL csv-header"; fail=1; }
[[ $(wc -l < "$csv") -gt 100 ]] && echo "ok   csv-rows" || { echo "FAIL csv-rows"; fail=1; }
exit $fail
