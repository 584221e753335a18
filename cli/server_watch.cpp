#include "server_watch.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace swima::cli {

void ServerWatch::PondEnded(double now_s, double cpu_s) {
  pond_end_s_ = last_busy_s_ = window_start_s_ = now_s;
  window_cpu_s_ = cpu_s;
}

bool ServerWatch::ShouldStop(double now_s, double cpu_s) {
  if (now_s - window_start_s_ >= kWindowS) {
    if (cpu_s >= 0 && window_cpu_s_ >= 0 &&
        cpu_s - window_cpu_s_ >= kBusyFraction * (now_s - window_start_s_))
      last_busy_s_ = now_s;
    window_start_s_ = now_s;
    window_cpu_s_ = cpu_s;
  }
  return now_s - last_busy_s_ > idle_s_ || now_s - pond_end_s_ > cap_s_;
}

double ProcessCpuS(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(f, line)) return -1;
  // the command name (field 2) is in parentheses and may hold spaces: count from its end
  const auto close = line.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(line.substr(close + 1));
  std::string field;
  double utime = -1, stime = -1;
  for (int i = 3; i <= 15 && rest >> field; ++i) {  // field 3 is the state
    if (i == 14) utime = std::strtod(field.c_str(), nullptr);
    if (i == 15) stime = std::strtod(field.c_str(), nullptr);
  }
  const long ticks = sysconf(_SC_CLK_TCK);
  if (utime < 0 || stime < 0 || ticks <= 0) return -1;
  return (utime + stime) / static_cast<double>(ticks);
}

}  // namespace swima::cli
