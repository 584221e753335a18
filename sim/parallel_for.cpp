#include "parallel_for.h"

#include <algorithm>

namespace swima::sim {

ParallelPool::ParallelPool(unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned k = 1; k < threads; ++k) workers_.emplace_back([this, k] { Worker(k); });
}

ParallelPool::~ParallelPool() {
  quit_.store(true);
  generation_.fetch_add(1, std::memory_order_acq_rel);
  generation_.notify_all();
  for (auto& w : workers_) w.join();
}

void ParallelPool::Work(unsigned part) {
  const size_t parts = workers_.size() + 1;
  const size_t begin = n_ * part / parts, end = n_ * (part + 1) / parts;
  for (size_t i = begin; i < end; ++i) call_(ctx_, i);
}

void ParallelPool::Run(size_t n, Call call, void* ctx) {
  n_ = n;
  call_ = call;
  ctx_ = ctx;
  pending_.store(static_cast<unsigned>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_acq_rel);  // publishes the job
  generation_.notify_all();
  Work(0);
  for (unsigned left = pending_.load(std::memory_order_acquire); left != 0;
       left = pending_.load(std::memory_order_acquire))
    pending_.wait(left, std::memory_order_acquire);
}

void ParallelPool::Worker(unsigned part) {
  uint64_t seen = 0;
  for (;;) {
    generation_.wait(seen, std::memory_order_acquire);
    seen = generation_.load(std::memory_order_acquire);
    if (quit_.load()) return;
    Work(part);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace swima::sim
