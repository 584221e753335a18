# bays.yaml (suite): a concave lake with three bays, agents started in one corner.
#
# A 3.0 m x 2.0 m outline: a 3.0 m x 1.0 m open basin along the bottom and three bays, each
# 0.70 m wide and 1.0 m deep, going up from it between two 0.45 m spits of land. Ten Swimas
# start packed in the lower-left corner; the sources sit at the head of the middle bay, at the
# head of the left bay and in the far (lower-right) corner, so every agent must leave the
# basin and turn inside a bay to find them.
#
#   swarm run missions/suite/bays.yaml --seed 3 --out runs/bays
#
# Units: metres, seconds, degrees (docs/mission_file.md; missions/pond_survey.yaml explains
# every key). Origin at the basin's lower-left corner, x right, y up.
#
# Is it feasible? The survey region (the outline inset by 0.1 m) is ~3.5 m^2: 0.12 m lanes
# add up to ~30 m, ~40 m with the turns at the bay heads. Ten Swimas with the server's range
# (515 s x 0.028 m/s x 0.8 = 11.5 m each, mission_server/survey.cpp) have ~115 m: ~3x. A bay
# 0.70 m wide leaves 0.50 m inside the margin, twice the 0.24 m of a U-turn at the planner's
# 0.12 m turning radius.

name: bays
description: >-
  Ten Swimas from one corner map three plumes at the heads of the bays of a concave lake.
seed: 1

clock:
  mode: lockstep

pond:
  boundary:                        # counter-clockwise from the lower-left corner
    - [0.00, 0.00]
    - [3.00, 0.00]
    - [3.00, 2.00]                 # right bay: x 2.30-3.00
    - [2.30, 2.00]
    - [2.30, 1.00]                 # spit of land, x 1.85-2.30
    - [1.85, 1.00]
    - [1.85, 2.00]                 # middle bay: x 1.15-1.85
    - [1.15, 2.00]
    - [1.15, 1.00]                 # spit of land, x 0.70-1.15
    - [0.70, 1.00]
    - [0.70, 2.00]                 # left bay: x 0.00-0.70
    - [0.00, 2.00]
  obstacles: []
  start_area:                      # the lower-left corner
    rectangle:
      min: [0.10, 0.10]
      max: [0.50, 0.50]
  tracker:                         # the default tracker (the paper's overhead camera)
    rate_hz: 20
    position_noise_m: 0.002
    heading_noise_deg: 1.0
    latency_s: 0.05

agents:
  count: 10
  placement:
    rule: grid                     # packed into pond.start_area
    heading_deg: 0                 # facing along the basin
    clearance_m: 0.05
    min_spacing_m: 0.06
  battery_capacity_mah: 14         # the paper's cell

pollution:
  model: plume                     # steady Gaussian plumes (the only truth world/ has today)
  sources:
    - name: bay_middle             # a drain at the head of the middle bay
      position: [1.50, 1.75]
      strength: 1.0                # concentration at the source (arbitrary units)
      spread_m: 0.15               # Gaussian standard deviation
    - name: bay_left               # a weaker seep at the head of the left bay
      position: [0.35, 1.80]
      strength: 0.6
      spread_m: 0.12
    - name: corner                 # in the far corner of the basin
      position: [2.80, 0.20]
      strength: 0.8
      spread_m: 0.15
  sensor:                          # the defaults of docs/mission_file.md
    sample_rate_hz: 10
    noise_std: 0.01
    response_time_s: 0.5

survey:
  margin_m: 0.1                    # region: the outline inset by 0.1 m
  swath_m: 0.12                    # as the default mission
  reserve_fraction: 0.2
  retrieval_point: [0.30, 0.30]    # back to the starting corner
  adaptive: true

end:
  max_time_s: 1200                 # twenty simulated minutes: beyond the battery's ~18 min
  when_survey_complete: true
  when_batteries_empty: true

outputs:
  screenshot_every_s: 60
  render: true
