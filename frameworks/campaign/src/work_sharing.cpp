#include "hamr/campaign/work_sharing.hpp"

#include <algorithm>

namespace hamr::campaign {

std::vector<std::size_t> hand_out(const std::vector<std::uint64_t>& wants, std::size_t& cursor, std::size_t total) {
  std::vector<std::size_t> out(wants.size(), 0);
  for (std::size_t r = 0; r < wants.size(); ++r) {
    const std::size_t left = cursor < total ? total - cursor : 0;
    out[r] = static_cast<std::size_t>(std::min<std::uint64_t>(wants[r], left));
    cursor += out[r];
  }
  return out;
}

std::size_t runs_wanted(std::size_t idle_threads, std::size_t queued, std::size_t finished_since_last_exchange) {
  const std::size_t depth = idle_threads + 1 + 2 * finished_since_last_exchange;
  return depth > queued ? depth - queued : 0;
}

void RunQueue::push(const std::vector<std::size_t>& runs) {
  if (runs.empty()) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    runs_.insert(runs_.end(), runs.begin(), runs.end());
  }
  ready_.notify_all();
}

void RunQueue::close() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

void RunQueue::cancel() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    runs_.clear();
    closed_ = true;
  }
  ready_.notify_all();
}

std::optional<std::size_t> RunQueue::pop() {
  std::unique_lock<std::mutex> lock(mutex_);
  ++waiting_;
  ready_.wait(lock, [&] { return !runs_.empty() || closed_; });
  --waiting_;
  if (runs_.empty()) return std::nullopt;
  const std::size_t run = runs_.front();
  runs_.pop_front();
  return run;
}

std::size_t RunQueue::queued() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return runs_.size();
}

std::size_t RunQueue::waiting() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return waiting_;
}

}  // namespace hamr::campaign
