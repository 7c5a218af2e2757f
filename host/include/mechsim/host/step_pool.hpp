#pragma once
// A small fixed thread pool for the step phase. start(task) lets every worker j in [1, threads) call
// task(j); the caller then does its own share (task(0), or anything) and finish() returns when every
// worker that took part is done. A worker that had not yet begun when finish() is called is not
// waited for: it skips the batch, so the caller must take over the work of late workers itself
// (the master's islands are claimed, so whoever comes first steps them).
//
// Waiting spins before it blocks: a fine-grained master hands out a batch every few tens of
// microseconds, and waking a thread blocked in a futex costs about as much on a virtual machine
// (the idle vCPU has halted and needs an interrupt from the hypervisor). The first kPauseSpin of a
// wait only execute `pause`; after that the spin also yields, so an oversubscribed machine still
// makes progress, and after kSpin the thread blocks. A master that goes on on one thread says so
// (rest()), and its workers block at once: a spinning thread would take a share of a loaded machine
// from the master's own thread.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace mechsim::host {

class StepPool {
 public:
  static constexpr std::chrono::microseconds kPauseSpin{50};
  static constexpr std::chrono::microseconds kSpin{2000};

  explicit StepPool(unsigned threads);
  ~StepPool();
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  unsigned threads() const noexcept { return static_cast<unsigned>(workers_.size()) + 1; }
  // `task` must not throw and must stay alive until finish() returns.
  void start(const std::function<void(unsigned)>& task);
  void finish();
  // start, task(0) on the caller, finish.
  void run(const std::function<void(unsigned)>& task);
  // No batch follows soon: the workers block now instead of spinning for kSpin (until start()).
  void rest() noexcept { resting_ = true; }

 private:
  // One per worker, on its own cache lines. `ticket` is batch << 2 | state: the caller opens a
  // batch (state 0), the worker joins it or the caller closes it first; `done` is the last batch
  // the worker finished.
  struct alignas(64) Worker {
    std::atomic<std::uint64_t> ticket{0};
    std::atomic<std::uint64_t> done{0};
    std::atomic<bool> sleeping{false};
    std::thread thread;
  };
  static constexpr std::uint64_t kJoined = 1, kClosed = 2;

  void work(unsigned j);

  std::vector<std::unique_ptr<Worker>> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  const std::function<void(unsigned)>* task_ = nullptr;
  std::uint64_t batch_ = 0;
  std::atomic<bool> stopping_{false}, resting_{true};
  std::atomic<bool> waiting_{false};  // the caller blocks in finish(): a finishing worker must notify
};

}  // namespace mechsim::host
