# fault_drill.yaml: every fault kind once, in an irregular pond, with agents on a line.
#
#   swarm run missions/fault_drill.yaml --out runs/faults
#
# Agent indices in faults are 0-based and must exist (`--agents N` is checked against them).
# A fault's args are optional unless noted; leaving out a duration means "until the end".

name: fault_drill
description: Six agents, one of each fault; checks that the swarm and the server recover.
seed: 11

clock:
  mode: realtime                   # paced against the wall clock ...
  realtime_factor: 4.0             # ... four simulated seconds per wall-clock second

pond:
  boundary:                        # an irregular pond, written clockwise (the loader reverses it)
    - [0.0, 0.2]
    - [0.3, 1.6]
    - [1.4, 1.9]
    - [2.6, 1.5]
    - [3.0, 0.6]
    - [2.2, 0.0]
    - [0.8, -0.1]
  obstacles:
    - [[1.5, 0.7], [1.8, 0.7], [1.8, 0.95], [1.5, 0.95]]   # a bare list: named obstacle0
    - name: reed_bed
      shape: {circle: {center: [2.4, 1.0], radius_m: 0.15, segments: 12}}

agents:
  count: 6
  placement:
    rule: line                     # evenly spaced from `from` to `to`, both ends included
    from: [0.4, 0.4]
    to: [0.6, 1.2]
    heading_deg: 15
  battery_capacity_mah: 14

pollution:
  model: plume
  sources:
    - {name: pipe, position: [1.0, 1.2], strength: 1.0, spread_m: 0.2}

survey:
  margin_m: 0.12
  swath_m: 0.15
  reserve_fraction: 0.25
  retrieval_point: [0.5, 0.8]

end:
  max_time_s: 1200

outputs:
  render: false                    # no frames: fault runs are for the logs and metrics

faults:
  - {kind: kill, agent: 0, at_s: 120}                                # dead for good
  - {kind: brownout, agent: 1, at_s: 60, args: {duration_s: 0.05}}  # MCU reset, then recovers
  - {kind: wire_burnout, agent: 2, at_s: 200, args: {tail: 2}}       # tail 2 stops (1 or 2)
  - {kind: firmware_hang, agent: 3, at_s: 300, args: {duration_s: 30}}
  - {kind: tracker_dropout, agent: 4, at_s: 150, args: {duration_s: 10}}
  - {kind: tracker_dropout, at_s: 400, args: {duration_s: 2}}         # no agent: every agent
  - {kind: dds_loss, agent: 5, at_s: 250, args: {duration_s: 20, loss_fraction: 0.5}}
  - {kind: dds_delay, at_s: 500, args: {delay_s: 0.3, duration_s: 60}} # delay_s is required
  - {kind: server_crash, at_s: 600, args: {restart_after_s: 5}}      # never per agent
