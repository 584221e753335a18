# /swarm/agent_telemetry: one agent's own estimate and health, about 10 Hz.
# DDS: rt/swarm/agent_telemetry, swarm_msgs::msg::dds_::AgentTelemetry_, keyed by agent_id.

# Values of firmware_state.
uint8 FIRMWARE_RUNNING=0
uint8 FIRMWARE_BROWNED_OUT=1
uint8 FIRMWARE_BOOTING=2
uint8 FIRMWARE_FAILSAFE=3
uint8 FIRMWARE_OFF=4

uint32 agent_id
uint32 seq
float64 time_s             # agent clock (simulation time)
float64 psi_hat_rad        # estimated heading
float64 psi_dot_hat_rad_s  # estimated yaw rate
float64 psi_d_rad          # desired heading in use
float64 u1                 # motor 1 duty cycle
float64 u2                 # motor 2 duty cycle
float64 battery_v
float64 soc                # state of charge, 0..1
uint8 firmware_state       # FIRMWARE_*
uint32 brownouts           # count since start
uint32 commands_rejected   # count since start
