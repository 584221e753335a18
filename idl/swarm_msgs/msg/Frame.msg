# /swarm/frame: one rendered image of the pond, encoded.
# DDS: rt/swarm/frame, swarm_msgs::msg::dds_::Frame_.
uint32 seq
float64 time_s
uint32 width
uint32 height
string encoding  # "png" or "jpeg"
uint8[] data     # IDL sequence<octet>: the same bytes on the wire
