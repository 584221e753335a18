# pond_survey.yaml: the default mission.
#
# A lab-scale pond (2.4 m x 1.6 m, rounded corners) with one rock near the middle, eight
# Swimas started in a grid near the left wall, and two steady pollution plumes to map.
#
#   swarm run missions/pond_survey.yaml --seed 3 --agents 20 --out runs/demo
#
# Units: metres, seconds, degrees (angles in the file only; the program uses radians).
# Coordinates: x to the right, y up, as seen by the overhead tracker; the origin is the
# pond's lower-left corner. Headings: 0 deg = +x, counter-clockwise positive.
# The schema, every default and every error message: docs/mission_file.md.
#
# Is the survey feasible? A Swima swims ~0.022 m/s and lasts ~18 min on a charge, about
# 24 m of travel; eight of them, keeping 20 % in reserve, have ~150 m to spend. The survey
# region below is ~2.9 m^2, so 0.12 m lanes add up to ~25 m, plus turns: a margin of ~4x.

name: pond_survey                  # used in output file names and the web UI
description: >-
  Eight Swimas map two steady plumes in a 2.4 m x 1.6 m lab pond with one rock.
seed: 1                            # every random draw in the run; `--seed` overrides it

clock:
  mode: lockstep                   # lockstep: as fast as possible; realtime: paced by the wall clock
  realtime_factor: 1.0             # realtime mode only: simulated seconds per wall-clock second
  # physics_dt_s: 0.001            # world step; leave it out to let the world choose

pond:
  # The pond wall. A shape is either a list of [x, y] points (either winding; the loader
  # makes it counter-clockwise) or one generator: rectangle, rounded_rectangle, ellipse, circle.
  boundary:
    rounded_rectangle:
      center: [1.2, 0.8]           # metres
      size: [2.4, 1.6]             # width, height in metres
      corner_radius_m: 0.3
      corner_segments: 8           # chords per quarter circle
  obstacles:                       # each: {name, shape}, or a bare list of points
    - name: rock                   # ~0.41 m x 0.30 m, an irregular stone near the middle
      shape:
        - [1.05, 0.75]
        - [1.20, 0.70]
        - [1.42, 0.74]
        - [1.45, 0.90]
        - [1.33, 1.00]
        - [1.12, 0.98]
        - [1.04, 0.88]
  start_area:                      # where `grid` placement puts agents unless it names an area
    rectangle:
      min: [0.12, 0.45]            # lower-left corner
      max: [0.42, 1.15]            # upper-right corner
  current_m_s: [0.001, 0.0]        # uniform water current [vx, vy]; drifts the plumes to +x
  tracker:                         # the overhead camera that measures every agent's pose
    rate_hz: 20
    position_noise_m: 0.002        # standard deviation per axis
    heading_noise_deg: 1.0         # standard deviation
    latency_s: 0.05

agents:
  count: 8                         # `--agents N` overrides it, keeping the placement rule
  placement:
    rule: grid                     # grid | line | explicit
    # area: {rectangle: {...}}     # grid only: the area to fill (default: pond.start_area)
    # spacing_m: 0.2               # grid only: fixed lattice spacing (default: the largest that fits)
    heading_deg: 0                 # initial heading of every agent: facing into the pond
    clearance_m: 0.05              # minimum distance from the wall and from obstacles
    min_spacing_m: 0.06            # minimum distance between two agents
  battery_capacity_mah: 14         # the paper's cell (it is quoted as 11 and 14 mAh)
  ideal_regulator: false           # true: no dropout, the whole charge is usable
  firmware:                        # overrides of the paper's Table I; leave out to keep them
    # c_e: 0.5                     # heading estimator constant (eq. 1)
    # u_max: 0.07                  # maximum duty cycle
    # c_p: 0.2674                  # proportional gain, per rad (u_max / 0.2618)
    # c_i: 0.01337                 # integral gain, per rad s (0.05 c_p)
    # c_1: 2                       # actuator mapping, tail 1 (eq. 4)
    # c_2: 1                       # actuator mapping, tail 2 (eq. 4)
    # t_s: 0.001                   # controller sampling time, s
    # f_a_hz: 2                    # actuation (PWM) frequency

pollution:
  model: plume                     # plume: steady Gaussian plumes; advection_diffusion: a time-stepped grid
  sources:
    - name: outfall                # a pipe in the upper-left of the pond
      position: [0.60, 1.25]
      strength: 1.0                # plume: concentration at the source (arbitrary units)
      spread_m: 0.20               # Gaussian standard deviation of the plume
    - name: seep                   # a weaker seep in the lower right
      position: [1.90, 0.40]
      strength: 0.6
      spread_m: 0.12
      # start_s: 0                 # time-varying sources: when it starts ...
      # stop_s: 900                # ... and stops (leave out: never)
  diffusivity_m2_s: 0.0005         # eddy diffusivity (advection_diffusion; also widens plumes downstream)
  grid_resolution_m: 0.05          # truth grid cell size
  background: 0.0                  # level everywhere away from sources
  sensor:                          # the concentration sensor each agent carries
    sample_rate_hz: 10
    noise_std: 0.01                # additive Gaussian noise, concentration units
    response_time_s: 0.5           # first-order lag

survey:
  # region: {...}                  # the area to cover; default: the pond inset by margin_m
  margin_m: 0.1                    # border left out of the default region
  swath_m: 0.12                    # lane spacing (sensor footprint)
  reserve_fraction: 0.2            # battery kept back for the trip to the retrieval point
  retrieval_point: [0.25, 0.80]    # where agents gather at the end (default: their start poses)
  adaptive: true                   # after the lanes, revisit where the map is least certain

end:
  max_time_s: 1800                 # hard stop, simulated seconds
  when_survey_complete: true       # stop once every lane is swum (and adaptive sampling is done)
  when_batteries_empty: true       # stop once every agent is out of charge

outputs:
  screenshot_every_s: 60           # a rendered frame every minute of simulated time (0: none)
  telemetry_every_s: 0             # telemetry.csv rows every so many simulated s (0: every 0.1 s step)
  log_checkpoint_every_s: 600      # checkpoint the server, compact mission.log (0: never)
  frame_width: 1280                # pixels
  frame_height: 720
  render: true                     # false: no rendering at all (faster, no screenshots or stream)
  # record: run.mcap               # every DDS topic as MCAP (ros2 profile), under --out
  # foxglove: 8766                 # Foxglove WebSocket server at [ADDR:]PORT, or off; default:
                                   # with --serve, the next port (README "Open a run in Foxglove")

faults: []                         # none here; see missions/fault_drill.yaml for every kind
