# lake_large.yaml (suite): a lake 20 m across surveyed by 200 Swimas spread over it.
#
# An elliptical lake 20 m x 12 m with two islands, 200 Swimas started on a grid over the
# whole water, and four broad plumes. Every agent has a short share of the lanes near where
# it starts: this is the suite's test of many agents at once (planning, DDS, the mapper's
# thousands of samples), kept small enough to run in well under a minute on 2 cores.
#
#   swarm run missions/suite/lake_large.yaml --seed 8 --out runs/lake
#
# Units: metres, seconds, degrees (docs/mission_file.md; missions/pond_survey.yaml explains
# every key). Origin at the lower-left corner of the lake's bounding box, x right, y up.
#
# The swath: 0.50 m, not the lab ponds' 0.12 m: the plumes here are 0.8-1.5 m wide (a field
# site's, as missions/scale_pond.yaml's), and a 0.12 m swath over 170 m^2 would be 1,400 m of
# lanes and a run of minutes. The tracker is scale_pond's coarser one (10 Hz, 0.01 m), a
# camera that sees 20 m.
#
# Is it feasible? The region (lake inset 0.3 m, minus the islands) is ~170 m^2: ~340 m of
# 0.50 m lanes, ~450 m with turns and transits. 200 Swimas at 11.5 m each
# (mission_server/survey.cpp's range) have ~2,300 m: ~5x; each swims ~2 m, two minutes.
# Wall time: ~4.6 simulated s per wall-clock s on this 2-core machine (render off, as the
# sweep runs it): the 240 s limit is under a minute.

name: lake_large
description: >-
  200 Swimas spread over a 20 m x 12 m lake with two islands map four broad plumes.
seed: 1

clock:
  mode: lockstep

pond:
  boundary:
    ellipse:
      center: [10, 6]
      radii: [10, 6]
      segments: 64                 # chords of ~0.8 m
  obstacles:
    - name: big_island             # 4 m x 2.4 m
      shape:
        ellipse:
          center: [13, 7]
          radii: [2.0, 1.2]
          rotation_deg: 25
          segments: 24
    - name: small_island
      shape:
        circle:
          center: [6, 4]
          radius_m: 0.8
          segments: 16
  tracker:                         # missions/scale_pond.yaml's camera for a large pond
    rate_hz: 10
    position_noise_m: 0.01
    heading_noise_deg: 2.0
    latency_s: 0.1

agents:
  count: 200
  placement:
    rule: grid                     # the lattice fills the lake (no area, no start_area)
    heading_deg: 90
    clearance_m: 0.30              # clear of the shore by more than a turning radius
    min_spacing_m: 0.06
  battery_capacity_mah: 14

pollution:
  model: plume
  sources:
    - name: inflow_west            # a stream at the west end
      position: [2.0, 6.0]
      strength: 1.0
      spread_m: 1.5
    - name: behind_big_island      # north-east of the big island, away from most agents
      position: [15.5, 9.0]
      strength: 0.8
      spread_m: 1.0
    - name: south_bay
      position: [10.0, 1.2]
      strength: 0.6
      spread_m: 1.0
    - name: east_end
      position: [18.5, 6.5]
      strength: 0.7
      spread_m: 0.8
  sensor:
    sample_rate_hz: 2              # the GP gets ~400 samples/s from 200 agents: 2 Hz is ample
    noise_std: 0.01
    response_time_s: 0.5

survey:
  margin_m: 0.3
  swath_m: 0.50
  reserve_fraction: 0.2
  # no retrieval_point: each agent returns to its start pose
  adaptive: true

end:
  max_time_s: 240                  # ~1.6x the ~150 s a clean survey takes; keeps a failing run
                                   # under a minute of wall time (~4.6 simulated s per wall s)
  when_survey_complete: true
  when_batteries_empty: true

outputs:
  screenshot_every_s: 60
  render: true
