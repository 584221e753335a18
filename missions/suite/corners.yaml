# corners.yaml (suite): sources tucked into the corners of a quadrilateral pond.
#
# A 2.8 m x 1.8 m four-sided pond with two acute corners (~60 deg) and two obtuse ones, no
# obstacles. Sources sit in three of the corners, 0.2-0.3 m from both walls, where lanes end
# and the agent turns; eight Swimas start packed in the fourth (south-west) corner.
#
#   swarm run missions/suite/corners.yaml --seed 7 --out runs/corners
#
# Units: metres, seconds, degrees (docs/mission_file.md; missions/pond_survey.yaml explains
# every key). Origin at the south-west corner, x right, y up.
#
# Is it feasible? The pond is ~3.9 m^2, the region (inset 0.1 m) ~3.3 m^2: ~28 m of 0.12 m
# lanes, ~36 m with turns. Eight Swimas at 11.5 m each (mission_server/survey.cpp's range)
# have ~92 m: ~2.5x.

name: corners
description: >-
  Eight Swimas from one corner map three plumes in the other corners of a four-sided pond.
seed: 1

clock:
  mode: lockstep

pond:
  boundary:                        # counter-clockwise from the south-west corner
    - [0.00, 0.00]
    - [2.80, 0.00]                 # south-east: acute (~60 deg)
    - [2.00, 1.40]                 # north-east: obtuse
    - [0.50, 1.80]                 # north-west
  obstacles: []
  start_area:                      # the south-west corner
    rectangle:
      min: [0.15, 0.10]
      max: [0.55, 0.40]
  tracker:
    rate_hz: 20
    position_noise_m: 0.002
    heading_noise_deg: 1.0
    latency_s: 0.05

agents:
  count: 8
  placement:
    rule: grid
    heading_deg: 0
    clearance_m: 0.05
    min_spacing_m: 0.06
  battery_capacity_mah: 14

pollution:
  model: plume
  sources:
    - name: south_east             # in the acute south-east corner
      position: [2.35, 0.15]
      strength: 1.0
      spread_m: 0.12
    - name: north_east
      position: [1.90, 1.25]
      strength: 0.8
      spread_m: 0.12
    - name: north_west
      position: [0.55, 1.55]
      strength: 0.6
      spread_m: 0.12
  sensor:
    sample_rate_hz: 10
    noise_std: 0.01
    response_time_s: 0.5

survey:
  margin_m: 0.1
  swath_m: 0.12
  reserve_fraction: 0.2
  retrieval_point: [0.40, 0.25]    # back to the starting corner
  adaptive: true

end:
  max_time_s: 1200
  when_survey_complete: true
  when_batteries_empty: true

outputs:
  screenshot_every_s: 60
  render: true
