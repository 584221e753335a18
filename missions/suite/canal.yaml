# canal.yaml (suite): a long narrow canal with a pinch narrower than four turning radii.
#
# A canal 5.0 m long and 0.70 m wide; half-way along, two banks jut in and leave a pinch
# 0.40 m wide, less than four of the planner's 0.12 m turning radii (0.48 m): no Swima can
# turn round in it, and inside the 0.1 m survey margin it is 0.20 m of water. Six Swimas
# start on a line along the canal's west end; one source is beyond the pinch, one at the
# east end, one just west of the pinch against the bank.
#
#   swarm run missions/suite/canal.yaml --seed 5 --out runs/canal
#
# Units: metres, seconds, degrees (docs/mission_file.md; missions/pond_survey.yaml explains
# every key). Origin at the canal's south-west corner, x along the canal, y across.
#
# The current: a canal is where a current matters, but the pond's truth (world/pollution.cpp)
# is steady Gaussian plumes that ignore pond.current_m_s and pollution.model; this mission
# leaves both at their defaults rather than claim a drift nobody simulates.
#
# Is it feasible? The region is ~4.8 m x 0.5 m = 2.4 m^2: four lanes of 4.8 m, ~20 m, plus
# ~5 m of transit from the west end. Six Swimas at 11.5 m each (mission_server/survey.cpp's
# range) have ~69 m: ~2.5x.

name: canal
description: >-
  Six Swimas map a 5 m canal through a pinch narrower than four turning radii.
seed: 1

clock:
  mode: lockstep

pond:
  boundary:                        # counter-clockwise from the south-west corner
    - [0.00, 0.00]
    - [2.20, 0.00]
    - [2.50, 0.15]                 # the south bank juts in 0.15 m ...
    - [2.80, 0.00]
    - [5.00, 0.00]
    - [5.00, 0.70]
    - [2.80, 0.70]
    - [2.50, 0.55]                 # ... and the north bank 0.15 m: a 0.40 m pinch
    - [2.20, 0.70]
    - [0.00, 0.70]
  obstacles: []
  tracker:
    rate_hz: 20
    position_noise_m: 0.002
    heading_noise_deg: 1.0
    latency_s: 0.05

agents:
  count: 6
  placement:
    rule: line                     # along the canal's centre line at the west end
    from: [0.20, 0.35]
    to: [1.20, 0.35]
    heading_deg: 0                 # facing east, along the canal
    clearance_m: 0.05
    min_spacing_m: 0.06
  battery_capacity_mah: 14

pollution:
  model: plume
  sources:
    - name: beyond_pinch           # east of the pinch, near the south bank
      position: [3.20, 0.20]
      strength: 1.0
      spread_m: 0.12
    - name: east_end               # the canal's east end
      position: [4.75, 0.45]
      strength: 0.7
      spread_m: 0.12
    - name: before_pinch           # west of the pinch, against the north bank
      position: [1.90, 0.55]
      strength: 0.5
      spread_m: 0.10
  sensor:
    sample_rate_hz: 10
    noise_std: 0.01
    response_time_s: 0.5

survey:
  margin_m: 0.1
  swath_m: 0.12
  reserve_fraction: 0.2
  retrieval_point: [0.30, 0.35]    # the west end, where they started
  adaptive: true

end:
  max_time_s: 1200
  when_survey_complete: true
  when_batteries_empty: true

outputs:
  screenshot_every_s: 60
  render: true
