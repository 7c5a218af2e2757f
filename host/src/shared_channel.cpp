#include "shared_channel.hpp"

#include <linux/futex.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>
#include <stdexcept>
#include <utility>

namespace mechsim::host {

// At the start of the file. The atomics are lock-free, so they work across processes; the turn word
// is also the futex both sides sleep on.
struct alignas(64) SharedChannel::Header {
  std::atomic<std::uint32_t> turn{0};  // the Side whose move it is
  std::atomic<std::uint32_t> sleeping[2] = {{0}, {0}};  // per Side: blocked (or about to) in FUTEX_WAIT
  std::atomic<std::uint64_t> fileBytes{0};
  std::uint64_t messageBytes = 0;
};

namespace {

constexpr std::size_t kPayload = 64;  // the header's size, rounded to a cache line
constexpr std::size_t kInitialBytes = 64 * 1024;
static_assert(sizeof(std::atomic<std::uint32_t>) == 4 && std::atomic<std::uint32_t>::is_always_lock_free);
static_assert(sizeof(SharedChannel::Side) == 4);

[[noreturn]] void fail(const char* what) {
  throw std::runtime_error(std::string("shared memory channel: ") + what + ": " + std::strerror(errno));
}

void pause() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

std::uint32_t* word(std::atomic<std::uint32_t>& a) noexcept { return reinterpret_cast<std::uint32_t*>(&a); }

}  // namespace

SharedChannel::SharedChannel(int fd) : fd_(fd) {}

SharedChannel SharedChannel::create() {
  const int fd = ::memfd_create("mechsim-worker", MFD_CLOEXEC);
  if (fd < 0) fail("memfd_create");
  SharedChannel c(fd);
  if (::ftruncate(fd, kInitialBytes) != 0) fail("ftruncate");
  c.map(kInitialBytes);
  new (c.mapped_) Header();
  c.header()->fileBytes.store(kInitialBytes);
  return c;
}

SharedChannel SharedChannel::attach(int fd) {
  SharedChannel c(fd);
  c.map(kInitialBytes);
  c.map(c.header()->fileBytes.load());
  return c;
}

SharedChannel::SharedChannel(SharedChannel&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), mapped_(std::exchange(other.mapped_, nullptr)),
      mappedBytes_(std::exchange(other.mappedBytes_, 0)) {}

SharedChannel::~SharedChannel() {
  if (mapped_ != nullptr) ::munmap(mapped_, mappedBytes_);
  if (fd_ >= 0) ::close(fd_);
}

SharedChannel::Header* SharedChannel::header() const noexcept { return static_cast<Header*>(mapped_); }

void SharedChannel::map(std::size_t bytes) {
  if (bytes == mappedBytes_) return;
  void* m = mapped_ == nullptr ? ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, 0)
                               : ::mremap(mapped_, mappedBytes_, bytes, MREMAP_MAYMOVE);
  if (m == MAP_FAILED) fail(mapped_ == nullptr ? "mmap" : "mremap");
  mapped_ = m;
  mappedBytes_ = bytes;
}

char* SharedChannel::reserve(std::size_t size) {
  const std::size_t file = header()->fileBytes.load(std::memory_order_acquire);
  if (file > mappedBytes_) map(file);  // the other side grew it
  if (kPayload + size > mappedBytes_) {
    const std::size_t grown = std::max(kPayload + size, 2 * mappedBytes_);
    if (::ftruncate(fd_, static_cast<off_t>(grown)) != 0) fail("ftruncate");
    map(grown);
    header()->fileBytes.store(grown, std::memory_order_release);
  }
  return static_cast<char*>(mapped_) + kPayload;
}

std::size_t SharedChannel::messageSize() const noexcept { return header()->messageBytes; }
void SharedChannel::setMessageSize(std::size_t size) noexcept { header()->messageBytes = size; }

void SharedChannel::post(Side from) noexcept {
  Header& h = *header();
  const Side to = from == Side::host ? Side::worker : Side::host;
  // seq_cst store, then load of the other's flag: with await's store-then-load one of the two sees
  // the other, so a sleeper is never left asleep.
  h.turn.store(static_cast<std::uint32_t>(to));
  if (h.sleeping[static_cast<std::uint32_t>(to)].load() != 0)
    ::syscall(SYS_futex, word(h.turn), FUTEX_WAKE, 1, nullptr, nullptr, 0);
}

bool SharedChannel::await(Side me, std::chrono::nanoseconds spin, std::chrono::nanoseconds slice,
                          const std::function<bool()>& stillWaiting) noexcept {
  Header& h = *header();
  const auto mine = static_cast<std::uint32_t>(me);
  // A few pauses catch an answer from the other core within a microsecond or two. Then yield: on
  // a loaded machine the other process often waits for this very core (a futex wake-up puts the
  // woken task on the waker's core), and spinning on `pause` there for 50 us made a trivial call
  // cost about 150 us, against 12 to 24 us yielding (IsolationOverhead, 2 cores, load average 6-8).
  constexpr unsigned kPauses = 32;
  const auto until = std::chrono::steady_clock::now() + spin;
  for (unsigned n = 1;; ++n) {
    if (h.turn.load(std::memory_order_acquire) == mine) return true;
    if (n <= kPauses) {
      pause();
    } else {
      ::sched_yield();
      if (std::chrono::steady_clock::now() >= until) break;
    }
  }
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(slice);
  const timespec timeout{static_cast<time_t>(seconds.count()), static_cast<long>((slice - seconds).count())};
  for (;;) {
    h.sleeping[mine].store(1);
    const std::uint32_t seen = h.turn.load();
    if (seen != mine)
      ::syscall(SYS_futex, word(h.turn), FUTEX_WAIT, seen, slice.count() > 0 ? &timeout : nullptr, nullptr, 0);
    h.sleeping[mine].store(0);
    if (h.turn.load(std::memory_order_acquire) == mine) return true;
    if (!stillWaiting()) return false;
  }
}

}  // namespace mechsim::host
