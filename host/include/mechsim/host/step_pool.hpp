#pragma once
// A small fixed thread pool for the step phase: run(count, task) calls task(i) for every i in
// [0, count) spread over `threads` threads (the caller is one of them) and returns when all are done.
// Which thread runs which i does not affect results as long as the tasks are independent.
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
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t count_ = 0;
  // Under mutex_: the next index to hand out and how many are done. The caller waits for the tasks,
  // never for the workers, so a worker that wakes late (a loaded machine) costs nothing.
  std::size_t next_ = 0;
  std::size_t done_ = 0;
  std::uint64_t batch_ = 0;
  bool stopping_ = false;
};

}  // namespace mechsim::host
