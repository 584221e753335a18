#!/usr/bin/env bash
# Hostile and wrong sweep files exit 2 quickly (well under a second each), before any run,
# with a file:line:col message naming the key; the example sweep expands to its 60 runs.
#   sweep_errors_test.sh SWARM MISSIONS_DIR
set -euo pipefail
swarm=$(realpath "$1") missions=$(realpath "$2")
source "$(dirname "$0")/../lib/dds_test_env.sh"
swima_work_dir sweep_errors
base="$missions/pond_survey.yaml"
fail=0

# expect NAME EXPECTED_MESSAGE_REGEX: writes $work/NAME.yaml from stdin, runs swarm sweep on it
expect() {
  local name=$1 want=$2 file="$work/$1.yaml" rc=0 t0 t1
  cat > "$file"
  t0=$(date +%s%N)
  timeout 10 "$swarm" sweep "$file" --out "$work/out-$name" > "$work/$name.out" 2>&1 || rc=$?
  t1=$(date +%s%N)
  local msg; msg=$(cat "$work/$name.out")
  if [[ $rc -ne 2 ]]; then echo "FAIL $name: exit $rc (want 2): $msg"; fail=1; return; fi
  if ! grep -Eq -- "$want" <<<"$msg"; then echo "FAIL $name: message '$msg' !~ /$want/"; fail=1; return; fi
  if [[ -e "$work/out-$name" ]]; then echo "FAIL $name: something ran ($work/out-$name exists)"; fail=1; return; fi
  echo "ok $name ($(( (t1 - t0) / 1000000 )) ms): $msg"
}

expect billion 'billion.yaml:5:3: axes: the sweep expands to 1000000000 runs; a sweep holds at most 100000' <<EOF2
name: big
base: $base
set: {outputs.render: false}
axes:
  seed: {from: 1, to: 1000}
  agents.count: {from: 1, to: 1000}
  survey.swath_m: {from: 1, to: 1000}
EOF2

expect list_range 'list_range.yaml:4:3: pond.obstacles\[3\].name: key path into a list out of range: pond.obstacles has 1 item in the base mission, \[3\] is out of range' <<EOF2
name: lr
base: $base
axes:
  pond.obstacles[3].name: [a, b]
EOF2

expect wrong_type 'wrong_type.yaml:4:21: agents.count: expected a whole number, got .many.' <<EOF2
name: wt
base: $base
axes:
  agents.count: [4, many]
EOF2

expect recursive_alias 'recursive_alias.yaml:4:.*YAML aliases \(\*name\) are not allowed' <<EOF2
name: ra
base: $base
axes:
  seed: &a [1, *a]
EOF2

expect no_such_key 'no_such_key.yaml:4:3: agents.firmware.u_maxx: .*u_max' <<EOF2
name: nk
base: $base
axes:
  agents.firmware.u_maxx: [0.05, 0.07]
EOF2

expect bad_value 'bad_value.yaml:4:21: agents.count: must be at least 1, got 0' <<EOF2
name: bv
base: $base
axes:
  agents.count: [4, 0]
EOF2

expect unknown_top 'unknown_top.yaml:3:1: axis: unknown key' <<EOF2
name: ut
base: $base
axis: {seed: [1]}
EOF2

expect scalar_into 'scalar_into.yaml:4:3: name.x: name is .pond_survey. in the base mission, not a mapping' <<EOF2
name: si
base: $base
set:
  name.x: 1
axes: {seed: [1]}
EOF2

# several base missions: a pattern that matches nothing, a bad pass rule, a suite mission's
# bad value blamed on the sweep file and named with its base
expect no_base_match 'no_base_match.yaml:2:7: base: no mission file matches .*/nope_\*.yaml' <<EOF2
name: nb
base: $missions/nope_*.yaml
axes: {seed: [1]}
EOF2

expect bad_pass 'bad_pass.yaml:4:7: pass: expected survey .*got .surveyy.' <<EOF2
name: bp
base: $base
axes: {seed: [1]}
pass: surveyy
EOF2

expect suite_bad_value 'suite_bad_value.yaml:4:21: agents.count: must be at least 1, got 0 \(in run 0001 \(mission=bays, agents.count=0\) of base mission .*bays.yaml\)' <<EOF2
name: sb
base: [$missions/suite/bays.yaml, $missions/suite/ring.yaml]
axes:
  agents.count: [4, 0]
EOF2

# the example sweep: 60 runs, every one checked by the mission loader
"$swarm" sweep "$missions/sweeps/pond_survey_seeds.yaml" --dry-run --out "$work/example" > "$work/dry.out"
n=$(grep -c '^  [0-9]' "$work/dry.out")
if [[ $n -ne 60 ]]; then echo "FAIL example: $n runs listed, want 60"; fail=1; else echo "ok example: 60 runs"; fi
grep -q '^  0059 seed=20 agents.count=12$' "$work/dry.out" || { echo "FAIL example: last run is not seed=20 agents.count=12"; fail=1; }
exit $fail
