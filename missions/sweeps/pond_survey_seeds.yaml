# pond_survey_seeds.yaml: the default mission over 20 seeds and 3 agent counts (60 runs).
#
#   swarm sweep missions/sweeps/pond_survey_seeds.yaml --jobs 2      # on this machine
#   swarm sweep missions/sweeps/pond_survey_seeds.yaml --slurm --max-parallel 20
#   swarm sweep missions/sweeps/pond_survey_seeds.yaml --collect    # sweep.csv, sweep.html
#
# The schema, every default and every error message: docs/sweeps.md.

name: pond_survey_seeds
description: Survey coverage and map error of the default pond over seeds and swarm sizes.
base: ../pond_survey.yaml          # relative to this file

set:                               # applied to every run before the axes
  outputs.render: false            # no frames: a sweep reads report.json, not pictures
  end.max_time_s: 600              # ten simulated minutes per run

axes:                              # mission key paths, as in docs/mission_file.md
  seed: {from: 1, to: 20}          # whole numbers, step 1
  agents.count: [4, 8, 12]

sampling: grid                     # every combination: 20 x 3 = 60 runs
repetitions: 1

collect:                           # report.json figures, by path; a list is summed
  - end_reason
  - sim_time_s
  - survey.coverage_fraction
  - survey.map_nrmse
  - survey.agents_lost
  - agents.energy_j
  - agents.brownouts
  - agents.wall_contacts

pass:                              # a run passes when it ends cleanly and these hold
  survey.coverage_fraction: {min: 0.5}
