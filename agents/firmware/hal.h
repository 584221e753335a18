// The hardware abstraction the Swima firmware sees: what the MCU's peripherals give it on
// each 1 ms tick and what its pins drive. No other hardware access exists.
#pragma once

#include <cstdint>

namespace swima::firmware {

// A heading command as it lands in the MCU's receive mailbox (radio or DDS adapter).
struct CommandMailbox {
  bool fresh = false;      // set by the link when a new command arrived since the last tick
  uint32_t seq = 0;        // sender's sequence number (must increase)
  double heading_rad = 0;  // desired heading in the robot's own (boot) frame
  bool enable = false;     // false: stop the tails and hold
};

struct HalInput {
  int16_t gyro_z_counts = 0;  // LSM6DSOX OUTZ_G register, two's complement
  CommandMailbox command;     // latest command, if any
};

struct HalOutput {
  bool tail_on[2] = {false, false};  // MOSFET gate of tail 1 (index 0) and tail 2 (index 1)
};

}  // namespace swima::firmware
