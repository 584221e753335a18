# scale_pond.yaml: a large pond for scaling runs, up to 10,000 agents.
#
#   swarm run missions/scale_pond.yaml --agents 10000 --out runs/scale10k
#
# 120 m x 120 m with an island and two rocks. Agents fill a 104 m x 104 m start area by the
# grid rule: the file's 1,000 agents stand ~3.3 m apart; `--agents 10000` puts them ~1 m
# apart (about one per square metre), the density the ARGoS comparison uses.
# Units and conventions as in pond_survey.yaml; the schema is docs/mission_file.md.
#
# Feasibility: ~14,000 m^2 at 0.12 m lanes is ~115 km of lanes; 10,000 Swimas carry ~240 km
# of travel, so only the largest runs can finish the survey; smaller runs end at max_time_s
# or when the batteries are empty. That is the point of a scaling run.

name: scale_pond
description: 120 m x 120 m pond, up to 10,000 agents, advection-diffusion pollution.
seed: 1

clock:
  mode: lockstep
  realtime_factor: 1.0             # ignored in lockstep mode

pond:
  boundary:
    rounded_rectangle:
      center: [60, 60]
      size: [120, 120]
      corner_radius_m: 10
      corner_segments: 6
  obstacles:
    - name: island                 # a 16 m x 10 m island right of the centre
      shape:
        ellipse:
          center: [72, 64]
          radii: [8, 5]
          rotation_deg: 15
          segments: 24
    - name: boulder
      shape:
        rectangle:
          center: [30, 90]
          size: [4, 3]
          rotation_deg: 20
    - name: stump
      shape:
        circle:
          center: [95, 30]
          radius_m: 3
          segments: 16
  start_area:
    rectangle:
      center: [60, 60]
      size: [104, 104]
  current_m_s: [0.01, 0.005]       # a slow drift to the upper right
  tracker:
    rate_hz: 10                    # a coarser tracker for a big pond
    position_noise_m: 0.01
    heading_noise_deg: 2.0
    latency_s: 0.1

agents:
  count: 1000                      # `--agents 10000` for the full-scale run
  placement:
    rule: grid                     # fills pond.start_area, skipping the obstacles
    heading_deg: 90                # all facing +y
    clearance_m: 0.05
    min_spacing_m: 0.06
  battery_capacity_mah: 14
  ideal_regulator: false

pollution:
  model: advection_diffusion       # a concentration grid, stepped with the current
  sources:
    - name: drain_west
      position: [15, 60]
      strength: 5.0                # emission, concentration units per second
      spread_m: 1.5                # Gaussian footprint of the emission
    - name: drain_north
      position: [60, 108]
      strength: 3.0
      spread_m: 1.0
    - name: spill                  # a spill that starts 2 minutes in and lasts 5 minutes
      position: [40, 30]
      strength: 20.0
      spread_m: 2.0
      start_s: 120
      stop_s: 420
    - name: seep_island
      position: [85, 70]
      strength: 1.0
      spread_m: 0.8
  diffusivity_m2_s: 0.01
  grid_resolution_m: 0.5           # 240 x 240 cells
  background: 0.02
  sensor:
    sample_rate_hz: 5
    noise_std: 0.02
    response_time_s: 0.5

survey:
  margin_m: 1.0                    # region: the pond inset by 1 m
  swath_m: 0.12
  reserve_fraction: 0.2
  adaptive: false                  # lanes only: adaptive sampling at this scale is its own study

end:
  max_time_s: 1200                 # 20 min: past the ~18 min a charge lasts
  when_survey_complete: true
  when_batteries_empty: true

outputs:
  screenshot_every_s: 120
  frame_width: 1920
  frame_height: 1080
  render: true
