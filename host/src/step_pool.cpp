#include "mechsim/host/step_pool.hpp"

namespace mechsim::host {

StepPool::StepPool(unsigned threads) {
  for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

StepPool::~StepPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

// Takes indices until none is left. Tasks are coarse (a component's doStep), so a mutex per index
// costs nothing measurable and keeps the hand-out simple.
void StepPool::drain() {
  for (;;) {
    std::size_t i;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= count_) return;
      i = next_++;
    }
    (*task_)(i);
  }
}

void StepPool::run(std::size_t count, const std::function<void(std::size_t)>& task) {
  if (workers_.empty() || count <= 1) {
    for (std::size_t i = 0; i < count; ++i) task(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    count_ = count;
    next_ = 0;
    busyWorkers_ = workers_.size();
    ++batch_;
  }
  wake_.notify_all();
  drain();
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [this] { return busyWorkers_ == 0; });
  task_ = nullptr;
}

void StepPool::work() {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || batch_ != seen; });
      if (stopping_) return;
      seen = batch_;
    }
    drain();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--busyWorkers_ == 0) finished_.notify_one();
    }
  }
}

}  // namespace mechsim::host
