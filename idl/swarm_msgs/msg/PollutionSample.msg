# /swarm/pollution_sample: one sensor reading; none may be lost (reliable, keep-all,
# transient-local). DDS: rt/swarm/pollution_sample, swarm_msgs::msg::dds_::PollutionSample_,
# keyed by agent_id.
uint32 agent_id
uint32 seq
float64 time_s
float64 reading
