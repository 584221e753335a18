# /swarm/step_ack: in lockstep a participant acknowledges it has processed a step.
# DDS: rt/swarm/step_ack, swarm_msgs::msg::dds_::StepAck_, keyed by participant_id.
uint32 participant_id
uint64 step
bool end_run
