# timed_sources.yaml (suite): sources that switch on and off during the survey.
#
# A 2.6 m x 1.8 m pond with one rock. A steady outfall runs all the time; a spill starts 90 s
# into the run and keeps going; a leak runs for the first 150 s and stops. The map is scored
# against the truth at the run's end (only the outfall and the spill), so a mapper that
# averages every sample over the run sees a leak that is no longer there. Eight Swimas start
# on a line along the south wall, facing north.
#
#   swarm run missions/suite/timed_sources.yaml --seed 6 --out runs/timed
#
# Units: metres, seconds, degrees (docs/mission_file.md; missions/pond_survey.yaml explains
# every key). Origin at the pond's lower-left corner, x right, y up.
#
# Is it feasible? The region (pond inset 0.1 m, minus the rock) is ~3.6 m^2: ~30 m of
# 0.12 m lanes, ~38 m with turns. Eight Swimas at 11.5 m each (mission_server/survey.cpp's
# range) have ~92 m: ~2.4x.

name: timed_sources
description: >-
  Eight Swimas map a steady outfall, a spill that starts at 90 s and a leak that stops at 150 s.
seed: 1

clock:
  mode: lockstep

pond:
  boundary:
    rounded_rectangle:
      center: [1.3, 0.9]
      size: [2.6, 1.8]
      corner_radius_m: 0.25
      corner_segments: 8
  obstacles:
    - name: rock                   # ~0.35 m x 0.25 m, north of the centre
      shape:
        - [1.20, 1.05]
        - [1.45, 1.00]
        - [1.55, 1.15]
        - [1.40, 1.28]
        - [1.20, 1.22]
  tracker:
    rate_hz: 20
    position_noise_m: 0.002
    heading_noise_deg: 1.0
    latency_s: 0.05

agents:
  count: 8
  placement:
    rule: line                     # along the south wall
    from: [0.40, 0.15]
    to: [2.20, 0.15]
    heading_deg: 90                # facing north, into the pond
    clearance_m: 0.05
    min_spacing_m: 0.06
  battery_capacity_mah: 14

pollution:
  model: plume                     # a source off is gone at once: no plume lingers in this truth
  sources:
    - name: outfall                # steady, in the north-west
      position: [0.50, 1.45]
      strength: 1.0
      spread_m: 0.15
    - name: spill                  # starts 90 s into the run, runs to the end
      position: [2.10, 1.30]
      strength: 1.2
      spread_m: 0.15
      start_s: 90
    - name: leak                   # runs for the first 150 s only: inactive at the end
      position: [1.90, 0.45]
      strength: 0.8
      spread_m: 0.12
      stop_s: 150
  sensor:
    sample_rate_hz: 10
    noise_std: 0.01
    response_time_s: 0.5

survey:
  margin_m: 0.1
  swath_m: 0.12
  reserve_fraction: 0.2
  retrieval_point: [1.30, 0.25]    # the middle of the south wall
  adaptive: true

end:
  max_time_s: 1200
  when_survey_complete: true
  when_batteries_empty: true

outputs:
  screenshot_every_s: 60
  render: true
