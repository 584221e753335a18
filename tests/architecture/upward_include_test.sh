#!/usr/bin/env bash
# check_layers.py must refuse world/ including sim/ (world is below sim) and name the line.
set -u
check=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/world" "$tmp/sim"
printf '#pragma once\n' >"$tmp/sim/sim_host.h"
printf '#pragma once\n#include "sim/sim_host.h"\n' >"$tmp/world/pond.h"
out=$(python3 "$check" "$tmp" 2>&1); rc=$?
if [[ $rc -eq 1 && "$out" == *"world/pond.h:2: world includes sim/sim_host.h"* ]]; then
  echo "ok: $out"
else
  echo "FAIL: rc=$rc: $out"; exit 1
fi
printf '#pragma once\n' >"$tmp/world/pond.h"
printf '#pragma once\n#include "world/pond.h"\n' >"$tmp/sim/sim_host.h"
python3 "$check" "$tmp" || { echo "FAIL: a downward include was refused"; exit 1; }
