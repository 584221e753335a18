# /swarm/sim_control: pause/resume/speed/kill/fault from the server or UI to the pond.
# DDS: rt/swarm/sim_control, swarm_msgs::msg::dds_::SimControl_.
uint32 seq
string command   # "pause", "resume", "speed", "kill", "fault"
uint32 agent_id  # target of kill/fault
float64 value    # speed factor for "speed", fault code for "fault"
