# /swarm/mission_status: the mission server's summary, once a simulated second, on each phase
# change and at the end (done); transient-local, so a late subscriber gets the last one.
# DDS: rt/swarm/mission_status, swarm_msgs::msg::dds_::MissionStatus_.
float64 time_s
string phase               # surveying, adaptive, homing, parked; done on the last one
float64 coverage_fraction  # 0..1
float64 map_nrmse          # normalised RMS error of the pollution map; NaN (no truth)
uint32 agents_alive
uint32 agents_total
bool done
string end_reason          # empty while running
