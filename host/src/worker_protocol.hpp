#pragma once
// The messages between an IsolatedComponent (host) and mechsim-worker, over a SharedChannel.
//
// Request: the count of deferred set calls and each of them (Call and arguments), then the Call and
// its arguments: numbers as count, value references, values (Boolean as one byte each); texts as
// length and bytes; a state as its values and texts. The host sends a set call with the next call
// instead of on its own (a step's inputs travel with its doStep: one round trip per step). The
// worker makes the deferred calls in order; the first that fails is the answer, its message saying
// it was deferred, and the call is not made; a warning's message is kept for the answer.
// Answer: Status, the component's lastMessage(), the call's results if the status succeeded
// (getters: the values; describe: the ComponentInfo; saveState: the state; doStep: the values of
// prefetchedVariables, so that the gets that follow a step need no round trip), then the FMU
// logger messages of the call (count; status, category, text each).
#include <chrono>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "mechsim/component.hpp"
#include "shared_channel.hpp"

namespace mechsim::host::worker {

enum class Call : std::uint32_t {
  describe, setReal, getReal, setInt64, getInt64, setBoolean, getBoolean, setString, getString,
  enterInitialization, exitInitialization, doStep, terminate, saveState, restoreState, quit,
};

const char* callName(Call c) noexcept;

// How long each side spins (yielding) on the turn word before it sleeps: as the master's step pool
// does, up to 2 ms, so that neither a plant's doStep (tens of microseconds) nor the master's rows
// between batches put a side to sleep, whose wake-up costs tens of microseconds on a VM.
inline constexpr std::chrono::microseconds kHostSpin{2000};
inline constexpr std::chrono::microseconds kWorkerSpin{2000};

// Booleans travel as one byte each (a bool's representation is the ABI's business).
template <class T>
using Wire = std::conditional_t<std::is_same_v<T, bool>, std::uint8_t, T>;

// Appends to the channel's message.
class MessageWriter {
 public:
  // Writes from byte `at` of the message on (after what was written before it).
  explicit MessageWriter(SharedChannel& channel, std::size_t at = 0) : channel_(channel), size_(at) {}
  std::size_t size() const noexcept { return size_; }
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&value, sizeof value);
  }
  void bytes(const void* data, std::size_t size) {
    if (size == 0) return;
    std::memcpy(channel_.reserve(size_ + size) + size_, data, size);
    size_ += size;
  }
  void text(const char* s) {
    const std::uint64_t size = s != nullptr ? std::strlen(s) : 0;
    put(size);
    bytes(s, size);
  }
  void text(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes(s.data(), s.size());
  }
  // Ends the message (before SharedChannel::post).
  void finish() noexcept { channel_.setMessageSize(size_); }

 private:
  SharedChannel& channel_;
  std::size_t size_;
};

// Reads the message the other side posted; a message shorter than its contents say is refused.
class MessageReader {
 public:
  explicit MessageReader(SharedChannel& channel) : data_(channel.message()), size_(channel.messageSize()) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    bytes(&value, sizeof value);
    return value;
  }
  void bytes(void* out, std::size_t size) {
    if (size > size_ - at_) throw std::runtime_error("malformed message from the other process (truncated)");
    if (size > 0) std::memcpy(out, data_ + at_, size);
    at_ += size;
  }
  void text(std::string& s) {
    const auto size = get<std::uint64_t>();
    if (size > size_ - at_) throw std::runtime_error("malformed message from the other process (truncated text)");
    s.assign(data_ + at_, static_cast<std::size_t>(size));
    at_ += static_cast<std::size_t>(size);
  }
  std::string text() {
    std::string s;
    text(s);
    return s;
  }
  // A count of elements of at least `elementBytes` each that the rest of the message can hold.
  std::size_t count(std::size_t elementBytes) {
    const auto n = get<std::uint64_t>();
    if (n > (size_ - at_) / elementBytes) throw std::runtime_error("malformed message from the other process (count)");
    return static_cast<std::size_t>(n);
  }

 private:
  const char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// What doStep's answer carries: the outputs of each numeric type, in info order (getters have no side
// effects, so reading them all after the step changes nothing; locals are left out, as an FMU may
// refuse them). Each group comes as
// one byte (1: the getter succeeded, 0: it did not and no values follow) and its values.
struct PrefetchedVariables {
  std::vector<ValueRef> reals, integers, booleans;  // Float64; Int64 and Enumeration; Boolean
};
PrefetchedVariables prefetchedVariables(const ComponentInfo& info);

// ComponentInfo, ComponentState and Value on the wire.
void put(MessageWriter& w, const ComponentInfo& info);
ComponentInfo getInfo(MessageReader& r);
void put(MessageWriter& w, const ComponentState& state);
void get(MessageReader& r, ComponentState& state);

}  // namespace mechsim::host::worker
