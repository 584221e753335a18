# single_agent.yaml: one Swima in a small tank. The smallest useful mission: for debugging
# the firmware, guidance and mapping end to end, and for the paper's single-robot runs.
#
#   swarm run missions/single_agent.yaml --out runs/one
#
# Only what differs from the defaults is written here (docs/mission_file.md lists them all).

name: single_agent
seed: 7

pond:
  boundary:                        # a 1.0 m x 0.6 m rectangular tank, given as points
    - [0.0, 0.0]
    - [1.0, 0.0]
    - [1.0, 0.6]
    - [0.0, 0.6]

agents:
  placement:
    rule: explicit                 # the listed poses; count defaults to how many there are
    poses:
      - [0.15, 0.30, 0]            # [x, y, heading_deg]

pollution:
  sources:
    - name: dye
      position: [0.70, 0.40]
      strength: 1.0
      spread_m: 0.10

survey:
  region:                          # an explicit region instead of the inset pond
    rectangle:
      min: [0.10, 0.10]
      max: [0.90, 0.50]            # 0.8 m x 0.4 m: ~2.7 m of lanes at 0.12 m
  swath_m: 0.12
  retrieval_point: [0.15, 0.30]
  adaptive: false

end:
  max_time_s: 600

outputs:
  screenshot_every_s: 30
