#pragma once
// A small fixed thread pool for the step phase: run(count, task) calls task(i) for every i in
// [0, count) spread over `threads` threads (the caller is one of them) and returns when all are done.
// Which thread runs which i does not affect results as long as the tasks are independent.
//
// Waiting spins briefly before it blocks: a master step hands out a batch every few tens of
// microseconds, and waking a thread from a futex costs about that much on a virtual machine, which
// would let the caller finish the whole batch alone. The spin yields, so an oversubscribed machine
// still makes progress, and it gives up after kSpin so an idle pool sleeps.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mechsim::host {

class StepPool {
 public:
  static constexpr std::chrono::microseconds kSpin{500};

  explicit StepPool(unsigned threads);
  ~StepPool();
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  unsigned threads() const noexcept { return static_cast<unsigned>(workers_.size()) + 1; }
  // `task` must not throw.
  void run(std::size_t count, const std::function<void(std::size_t)>& task);

 private:
  void work();
  void drain();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  // Written under mutex_. next_ is the next index to hand out, done_ how many are finished. The
  // caller waits for the tasks, never for the workers, so a worker that wakes late (a loaded
  // machine) costs nothing. batch_, done_ and stopping_ are atomic only so that a spinning thread
  // may peek at them without the lock.
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t count_ = 0;
  std::size_t next_ = 0;
  std::atomic<std::size_t> done_{0};
  std::atomic<std::uint64_t> batch_{0};
  std::atomic<bool> stopping_{false};
};

}  // namespace mechsim::host
