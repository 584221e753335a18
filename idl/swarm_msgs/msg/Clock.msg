# /swarm/clock: the pond's simulation clock, one sample per step.
# DDS: rt/swarm/clock, swarm_msgs::msg::dds_::Clock_.
uint64 step
float64 time_s
bool paused
uint32 poses_published
uint32 telemetry_published
