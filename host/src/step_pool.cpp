#include "mechsim/host/step_pool.hpp"

namespace mechsim::host {

namespace {

void pause() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// Spins until `ready` holds (returns true) or kSpin has passed (returns false); see the header.
template <class Ready>
bool spinUntil(Ready ready) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  for (unsigned n = 1;; ++n) {
    if (ready()) return true;
    pause();
    if (n % 64 != 0) continue;  // the clock is read every few microseconds only
    const auto spent = Clock::now() - start;
    if (spent > StepPool::kSpin) return false;
    if (spent > StepPool::kPauseSpin) std::this_thread::yield();
  }
}

}  // namespace

StepPool::StepPool(unsigned threads) {
  for (unsigned j = 1; j < threads; ++j) workers_.push_back(std::make_unique<Worker>());
  for (unsigned j = 1; j < threads; ++j) workers_[j - 1]->thread = std::thread([this, j] { work(j); });
}

StepPool::~StepPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w->thread.join();
}

void StepPool::start(const std::function<void(unsigned)>& task) {
  task_ = &task;
  ++batch_;
  resting_.store(false, std::memory_order_relaxed);
  bool asleep = false;
  for (auto& w : workers_) {
    w->ticket.store(batch_ << 2);  // seq_cst: pairs with the worker's store of `sleeping`
    asleep = asleep || w->sleeping.load();
  }
  if (asleep) {
    { std::lock_guard<std::mutex> lock(mutex_); }  // a worker between its check and its wait gets the notify
    wake_.notify_all();
  }
}

void StepPool::finish() {
  for (auto& w : workers_) {
    std::uint64_t open = batch_ << 2;
    if (w->ticket.compare_exchange_strong(open, open | kClosed)) continue;  // it never began
    const auto finished = [&] { return w->done.load() == batch_; };  // seq_cst after `waiting_`
    if (!spinUntil(finished)) {
      std::unique_lock<std::mutex> lock(mutex_);
      waiting_ = true;  // seq_cst: the worker reads it after storing `done`
      finished_.wait(lock, finished);
      waiting_ = false;
    }
  }
}

void StepPool::run(const std::function<void(unsigned)>& task) {
  start(task);
  task(0);
  finish();
}

void StepPool::work(unsigned j) {
  Worker& me = *workers_[j - 1];
  std::uint64_t seen = 0;
  const auto released = [&] { return stopping_.load() || me.ticket.load() >> 2 != seen; };  // seq_cst after `sleeping`
  for (;;) {
    if (!spinUntil([&] { return released() || resting_.load(std::memory_order_relaxed); }) || !released()) {
      std::unique_lock<std::mutex> lock(mutex_);
      me.sleeping = true;  // seq_cst: the caller reads it after publishing a ticket
      wake_.wait(lock, released);
      me.sleeping = false;
    }
    if (stopping_) return;
    std::uint64_t open = me.ticket.load() & ~std::uint64_t{3};
    seen = open >> 2;
    if (!me.ticket.compare_exchange_strong(open, open | kJoined)) continue;  // closed: the caller took over
    (*task_)(j);
    me.done.store(seen);  // seq_cst: pairs with the caller's store of `waiting_`
    if (waiting_.load()) {
      { std::lock_guard<std::mutex> lock(mutex_); }  // a caller between its check and its wait gets the notify
      finished_.notify_all();
    }
  }
}

}  // namespace mechsim::host
