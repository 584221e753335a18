// A fixed team of threads for the pond's per-agent work. For(n, fn) runs fn(i) for i in [0, n),
// item ranges split statically over the team (the caller runs the first range). Each call must
// touch only item i's state, so results do not depend on the thread count or on scheduling and
// lockstep runs stay bit-identical. Idle workers block (futex-based std::atomic::wait) instead
// of spinning: on 2 shared cores a spinning worker starves the mission server and the other
// half of the team (measured: 1000 agents free-run, real-time factor 0.66 with OpenMP's
// default spinning, 4.0 blocking, 1.9 on one thread).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

namespace swima::sim {

class ParallelPool {
 public:
  // `threads` in all, the caller included; 0: one per core.
  explicit ParallelPool(unsigned threads = 0);
  ~ParallelPool();
  ParallelPool(const ParallelPool&) = delete;
  ParallelPool& operator=(const ParallelPool&) = delete;

  unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1; }

  template <typename Fn>
  void For(size_t n, Fn&& fn) {
    if (workers_.empty() || n < kMinParallel) {
      for (size_t i = 0; i < n; ++i) fn(i);
      return;
    }
    using F = std::remove_reference_t<Fn>;
    Run(
        n, [](void* ctx, size_t i) { (*static_cast<F*>(ctx))(i); }, &fn);
  }

 private:
  // below this many items the hand-over costs more than it saves
  static constexpr size_t kMinParallel = 64;
  using Call = void (*)(void*, size_t);
  void Run(size_t n, Call call, void* ctx);
  void Work(unsigned part);
  void Worker(unsigned part);

  std::vector<std::thread> workers_;
  std::atomic<uint64_t> generation_{0};
  std::atomic<unsigned> pending_{0};
  std::atomic<bool> quit_{false};
  size_t n_ = 0;
  Call call_ = nullptr;
  void* ctx_ = nullptr;
};

}  // namespace swima::sim
