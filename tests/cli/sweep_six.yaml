# The 6-run sweep of tests/cli/sweep_local_test.sh and sweep_slurm_test.sh: 15 simulated s each.
name: six
base: ../../missions/pond_survey.yaml
set: {end.max_time_s: 15, outputs.render: false}
axes:
  seed: [1, 2, 3]
  agents.count: [2, 3]
