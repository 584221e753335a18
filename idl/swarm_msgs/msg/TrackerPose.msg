# /swarm/tracker_pose: the overhead tracker's measurement of one agent.
# DDS: rt/swarm/tracker_pose, swarm_msgs::msg::dds_::TrackerPose_, keyed by agent_id.
uint32 agent_id
uint32 seq
float64 stamp_s  # time the pose was measured
float64 x_m
float64 y_m
float64 psi_rad
