# ring.yaml (suite): a round pond whose large central island leaves a ring of water.
#
# A pond 2.8 m across with an island 1.6 m across in the middle: the water is a ring 0.6 m
# wide (0.5 m inside the survey margin), so every lane is cut by the island and the plan must
# go round it. Eight Swimas start on a line on the left of the ring; one source sits behind
# the island (on the far side from the start), one at the top of the ring.
#
#   swarm run missions/suite/ring.yaml --seed 2 --out runs/ring
#
# Units: metres, seconds, degrees (docs/mission_file.md; missions/pond_survey.yaml explains
# every key). Origin at the lower-left corner of the pond's bounding box, x right, y up.
#
# Is it feasible? The region (the ring inset by 0.1 m from the outer wall) is
# pi (1.3^2 - 0.8^2) = 3.3 m^2: ~28 m of 0.12 m lanes, ~45 m with the many short lanes'
# turns. Eight Swimas at 11.5 m each (mission_server/survey.cpp's range) have ~92 m: ~2x.

name: ring
description: >-
  Eight Swimas map the ring of water round a large central island, one plume behind it.
seed: 1

clock:
  mode: lockstep

pond:
  boundary:
    circle:
      center: [1.5, 1.5]
      radius_m: 1.4
      segments: 48                 # chords of ~0.18 m
  obstacles:
    - name: island                 # 1.6 m across: the region is a ring
      shape:
        circle:
          center: [1.5, 1.5]
          radius_m: 0.8
          segments: 40
  tracker:
    rate_hz: 20
    position_noise_m: 0.002
    heading_noise_deg: 1.0
    latency_s: 0.05

agents:
  count: 8
  placement:
    rule: line                     # a vertical line in the left part of the ring
    from: [0.35, 1.10]             # 0.45 m from the island, >= 0.15 m from the wall
    to: [0.35, 1.90]
    heading_deg: 90                # facing up the ring
    clearance_m: 0.05
    min_spacing_m: 0.06
  battery_capacity_mah: 14

pollution:
  model: plume
  sources:
    - name: behind_island          # on the far side of the island from the start
      position: [2.55, 1.45]
      strength: 1.0
      spread_m: 0.15
    - name: north                  # at the top of the ring
      position: [1.55, 2.60]
      strength: 0.7
      spread_m: 0.12
  sensor:
    sample_rate_hz: 10
    noise_std: 0.01
    response_time_s: 0.5

survey:
  margin_m: 0.1
  swath_m: 0.12
  reserve_fraction: 0.2
  # no retrieval_point: each agent returns to its start pose
  adaptive: true

end:
  max_time_s: 1200
  when_survey_complete: true
  when_batteries_empty: true

outputs:
  screenshot_every_s: 60
  render: true
