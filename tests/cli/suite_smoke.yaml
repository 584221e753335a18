# The suite's smoke sweep (tests/cli/suite_smoke_test.sh): every missions/suite/ pond, seeds 1
# and 2, 20 simulated s each: every mission starts and runs, and the table and page are
# written. Runs end at the time limit, so none passes; the test checks the table, not passes.
name: suite_smoke
base: ../../missions/suite/*.yaml
set: {end.max_time_s: 20, outputs.render: false}
axes:
  seed: [1, 2]
collect: [end_reason, survey.coverage_fraction, survey.agents_retrieved, agents.time_stalled_s]
pass: survey
