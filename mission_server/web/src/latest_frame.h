// The newest JPEG frame, shared between the publisher and the viewers. Holds one frame:
// publishing replaces it, viewers that are behind skip to it, memory never grows with them.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace swima::web::detail {

struct Frame {
  std::vector<std::uint8_t> jpeg;
  double sim_time_s = 0.0;
  std::uint64_t sequence = 0;  // 1 for the first frame published, then 2, 3, ...
};

class LatestFrame {
 public:
  LatestFrame();

  // O(1) under a lock that only ever guards a pointer copy: never waits for a viewer.
  void Publish(std::vector<std::uint8_t> jpeg, double sim_time_s);
  std::shared_ptr<const Frame> Latest() const;

  // Waits until not_before, then until a frame newer than `after_sequence` exists, at most
  // until `deadline` (>= not_before). Returns it, or null on timeout or after Shutdown().
  std::shared_ptr<const Frame> WaitNewer(std::uint64_t after_sequence,
                                         std::chrono::steady_clock::time_point not_before,
                                         std::chrono::steady_clock::time_point deadline);
  // Wakes every waiter; WaitNewer returns null from then on.
  void Shutdown();
  bool ShuttingDown() const;

  // Frame buffers alive: the newest plus those viewers are still sending.
  int BuffersAlive() const { return buffers_alive_->load(); }
  std::uint64_t Published() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::shared_ptr<const Frame> latest_;
  std::uint64_t sequence_ = 0;
  bool shutdown_ = false;
  std::shared_ptr<std::atomic<int>> buffers_alive_;
};

}  // namespace swima::web::detail
