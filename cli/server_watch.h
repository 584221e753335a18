// When `swarm run` gives up on a mission server that outlives the pond. After the pond's last
// step the server drains, maps and writes its report; the map of a large run takes minutes
// (it grows with the area the swarm visited), so no fixed grace fits every run. The server is
// stopped only when it has been idle for `idle_s` (under 10 % of a core in every 5 s window:
// it waits on something that will not come), or `cap_s` after the pond ended, whatever it is
// doing.
#pragma once

#include <sys/types.h>

namespace swima::cli {

class ServerWatch {
 public:
  ServerWatch(double idle_s, double cap_s) : idle_s_(idle_s), cap_s_(cap_s) {}

  // `now_s` on any steady clock; `cpu_s` the server's CPU time so far (ProcessCpuS), or a
  // negative value when it cannot be read (then only the cap and idle time since the pond's
  // end count).
  void PondEnded(double now_s, double cpu_s);
  bool ShouldStop(double now_s, double cpu_s);

 private:
  static constexpr double kWindowS = 5.0;
  static constexpr double kBusyFraction = 0.1;
  double idle_s_, cap_s_;
  double pond_end_s_ = 0, last_busy_s_ = 0;
  double window_start_s_ = 0, window_cpu_s_ = -1;  // CPU time when the window began
};

// utime + stime of a process in seconds from /proc/PID/stat; -1 if it cannot be read.
double ProcessCpuS(pid_t pid);

}  // namespace swima::cli
