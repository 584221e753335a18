# islands.yaml (suite): an irregular pond with three islands, agents spread over the water.
#
# A 3.2 m x 2.2 m pond of irregular outline with three islands (0.3 to 0.5 m across). Twelve
# Swimas start spread over the whole pond (a grid over the water, clear of the islands); the
# sources lie in the lee of the islands, each between an island and the wall, where a lane
# planner that ignores the islands would leave gaps.
#
#   swarm run missions/suite/islands.yaml --seed 4 --out runs/islands
#
# Units: metres, seconds, degrees (docs/mission_file.md; missions/pond_survey.yaml explains
# every key). Origin at the lower-left corner of the bounding box, x right, y up.
#
# Is it feasible? The region (pond inset 0.1 m, minus the islands) is ~5.0 m^2: ~42 m of
# 0.12 m lanes, ~55 m with turns round the islands. Twelve Swimas at 11.5 m each
# (mission_server/survey.cpp's range) have ~138 m: ~2.5x.

name: islands
description: >-
  Twelve Swimas spread over an irregular pond map three plumes hidden behind its islands.
seed: 1

clock:
  mode: lockstep

pond:
  boundary:                        # counter-clockwise
    - [0.20, 0.00]
    - [1.60, 0.10]
    - [3.00, 0.00]
    - [3.20, 0.60]
    - [3.10, 1.40]
    - [3.20, 2.10]
    - [2.20, 2.20]
    - [1.30, 2.05]
    - [0.30, 2.20]
    - [0.00, 1.50]
    - [0.10, 0.70]
  obstacles:
    - name: west_island            # ~0.5 m x 0.4 m
      shape:
        ellipse:
          center: [0.85, 1.35]
          radii: [0.25, 0.20]
          rotation_deg: 20
          segments: 20
    - name: east_island            # ~0.45 m x 0.35 m, a rough stone
      shape:
        - [2.20, 0.70]
        - [2.50, 0.65]
        - [2.65, 0.85]
        - [2.50, 1.05]
        - [2.25, 1.00]
    - name: north_rock             # 0.30 m across
      shape:
        circle:
          center: [1.90, 1.65]
          radius_m: 0.15
          segments: 16
  tracker:
    rate_hz: 20
    position_noise_m: 0.002
    heading_noise_deg: 1.0
    latency_s: 0.05

agents:
  count: 12
  placement:
    rule: grid                     # no area and no start_area: the lattice fills the pond
    heading_deg: 0
    clearance_m: 0.10              # a turning radius from walls and islands
    min_spacing_m: 0.06
  battery_capacity_mah: 14

pollution:
  model: plume
  sources:
    - name: lee_west               # between the west island and the west wall
      position: [0.40, 1.45]
      strength: 1.0
      spread_m: 0.12
    - name: lee_east               # between the east island and the east wall
      position: [2.90, 0.85]
      strength: 0.8
      spread_m: 0.12
    - name: lee_north              # between the north rock and the north shore
      position: [1.95, 1.95]
      strength: 0.6
      spread_m: 0.10
  sensor:
    sample_rate_hz: 10
    noise_std: 0.01
    response_time_s: 0.5

survey:
  margin_m: 0.1
  swath_m: 0.12
  reserve_fraction: 0.2
  retrieval_point: [1.60, 0.40]    # the middle of the south shore
  adaptive: true

end:
  max_time_s: 1200
  when_survey_complete: true
  when_batteries_empty: true

outputs:
  screenshot_every_s: 60
  render: true
