# suite.yaml: every mission of missions/suite/ over seeds 1..20, judged by the survey's pass
# rule (issue #14: survey_complete, coverage >= 0.95, map NRMSE <= 0.15, every source active
# at the end within 0.15 m, no contact, no brown-out, no agent lost, every agent retrieved).
#
#   swarm sweep missions/sweeps/suite.yaml --jobs 2      # runs, then writes the table
#   swarm sweep missions/sweeps/suite.yaml --collect     # the table again from the runs so far
#
# OUT (default sweeps/suite) gets sweep.csv (a row per run, with why it failed),
# pass_rates.csv (per mission and per seed) and sweep.html. The schema: docs/sweeps.md.

name: suite
description: The survey on every pond of missions/suite/, 20 seeds each.
base: ../suite/*.yaml              # each file a value of the `mission` axis, in name order

set:
  outputs.render: false            # a sweep reads report.json, not pictures

axes:
  seed: {from: 1, to: 20}

collect:
  - end_reason
  - sim_time_s
  - survey.coverage_fraction
  - survey.map_nrmse
  - survey.agents_lost
  - survey.agents_retrieved
  - agents.brownouts
  - agents.obstacle_contacts
  - agents.wall_contacts
  - agents.time_stalled_s

pass: survey                       # the rule of cli/survey_pass.h
