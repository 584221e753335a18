# /swarm/heading_command: the mission server's heading set-point for one agent.
# DDS: rt/swarm/heading_command, swarm_msgs::msg::dds_::HeadingCommand_, keyed by agent_id.
uint32 agent_id
uint32 seq
float64 heading_rad
bool enable  # false: motors off
