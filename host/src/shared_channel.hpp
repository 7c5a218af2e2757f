#pragma once
// A call channel between the host and one worker process: a memfd mapped by both, holding one
// message at a time (the request, then in the same bytes its answer) and a turn word. Whoever posts
// flips the turn; the other side spins on it (a few pauses, then yielding the core), then sleeps on
// it as a futex, which the poster wakes only if it sleeps. The payload
// grows on demand (the writer enlarges the file; the reader maps the new size before it reads).
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace mechsim::host {

class SharedChannel {
 public:
  enum class Side : std::uint32_t { host = 0, worker = 1 };

  // The host's end: a new memfd (close-on-exec; the worker is handed it by number).
  static SharedChannel create();
  // The worker's end, from the inherited descriptor.
  static SharedChannel attach(int fd);
  SharedChannel(SharedChannel&& other) noexcept;
  SharedChannel& operator=(SharedChannel&&) = delete;
  ~SharedChannel();

  int fd() const noexcept { return fd_; }

  // The message's bytes: room for `size` bytes (growing the file), or what the other side posted.
  char* reserve(std::size_t size);
  const char* message() { return reserve(0); }
  std::size_t messageSize() const noexcept;
  void setMessageSize(std::size_t size) noexcept;

  // Hands the message to the other side.
  void post(Side from) noexcept;
  // Waits until the other side posts to `me`. Spins for `spin`, then sleeps in slices of `slice`
  // (0: one sleep until woken) and calls `stillWaiting` after each: returning false gives up (false
  // is returned).
  bool await(Side me, std::chrono::nanoseconds spin, std::chrono::nanoseconds slice,
             const std::function<bool()>& stillWaiting) noexcept;

 private:
  struct Header;
  explicit SharedChannel(int fd);
  void map(std::size_t bytes);
  Header* header() const noexcept;

  int fd_ = -1;
  void* mapped_ = nullptr;
  std::size_t mappedBytes_ = 0;
};

}  // namespace mechsim::host
