#include "latest_frame.h"

namespace swima::web::detail {

LatestFrame::LatestFrame() : buffers_alive_(std::make_shared<std::atomic<int>>(0)) {}

void LatestFrame::Publish(std::vector<std::uint8_t> jpeg, double sim_time_s) {
  // build the frame outside the lock; the counter outlives this object if a viewer does
  auto* frame = new Frame{std::move(jpeg), sim_time_s, 0};
  ++*buffers_alive_;
  std::shared_ptr<const Frame> next(frame, [alive = buffers_alive_](const Frame* f) {
    delete f;
    --*alive;
  });
  std::shared_ptr<const Frame> previous;  // released after the lock, on this thread or a viewer's
  {
    std::lock_guard<std::mutex> lock(mutex_);
    frame->sequence = ++sequence_;
    previous = std::move(latest_);
    latest_ = std::move(next);
  }
  changed_.notify_all();
}

std::shared_ptr<const Frame> LatestFrame::Latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

std::shared_ptr<const Frame> LatestFrame::WaitNewer(
    std::uint64_t after_sequence, std::chrono::steady_clock::time_point not_before,
    std::chrono::steady_clock::time_point deadline) {
  std::unique_lock<std::mutex> lock(mutex_);
  // the viewer's rate limit first, then a newer frame
  changed_.wait_until(lock, not_before, [&] { return shutdown_; });
  changed_.wait_until(lock, deadline, [&] {
    return shutdown_ || (latest_ != nullptr && latest_->sequence > after_sequence);
  });
  if (shutdown_ || latest_ == nullptr || latest_->sequence <= after_sequence) return nullptr;
  return latest_;
}

void LatestFrame::Shutdown() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    shutdown_ = true;
  }
  changed_.notify_all();
}

bool LatestFrame::ShuttingDown() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return shutdown_;
}

std::uint64_t LatestFrame::Published() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sequence_;
}

}  // namespace swima::web::detail
