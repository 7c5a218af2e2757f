#include "mechsim/host/step_pool.hpp"

namespace mechsim::host {

namespace {

// Spins (yielding) until `ready` holds or kSpin has passed; returns whether it holds.
template <class Ready>
bool spinUntil(Ready ready) {
  const auto deadline = std::chrono::steady_clock::now() + StepPool::kSpin;
  while (!ready()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::yield();
  }
  return true;
}

}  // namespace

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
  std::unique_lock<std::mutex> lock(mutex_);
  while (next_ < count_) {
    const std::size_t i = next_++;
    const auto* task = task_;
    lock.unlock();
    (*task)(i);
    lock.lock();
    if (++done_ == count_) finished_.notify_one();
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
    done_ = 0;
    ++batch_;
  }
  wake_.notify_all();
  drain();
  const auto allDone = [this, count] { return done_ == count; };
  std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
  if (!spinUntil(allDone)) {
    lock.lock();
    finished_.wait(lock, allDone);
  } else {
    lock.lock();
  }
  count_ = 0;  // a worker waking late finds nothing to take
}

void StepPool::work() {
  std::uint64_t seen = 0;
  const auto released = [&] { return stopping_.load() || batch_ != seen; };
  for (;;) {
    if (!spinUntil(released)) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, released);
    }
    if (stopping_) return;
    seen = batch_;
    drain();
  }
}

}  // namespace mechsim::host
