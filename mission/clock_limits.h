// The range of a real-time factor (simulated seconds per wall second), one for every place that
// takes one: the mission file's clock.realtime_factor, `--realtime`, the web UI's speed command
// (the page reads it from GET /api/limits, the server's command parser checks it) and the pond's
// SimControl handling (sim/sim_controls.h). Header only, no dependencies.
#pragma once

namespace swima::mission {

// Outside [kMin, kMax] a real-time factor is not a speed but a typo or an attack on the pacing:
// below kMin the wall time of a step ((t - t_anchor) / factor) overflows the clock (1e-300 made
// duration_cast UB and sleep_until wait forever: found by fuzz_sim_controls); 1e-3 is one
// simulated second per 17 wall minutes, slower than anyone watches. Above kMax a 0.1 s step
// would be paced at 0.1 us, below what the pond's sleep can resolve.
inline constexpr double kMinRealtimeFactor = 1e-3;
inline constexpr double kMaxRealtimeFactor = 1e6;

}  // namespace swima::mission
