#pragma once
// A component run in a worker process of its own (mechsim-worker), presented to the master as any
// other Component: every call goes over a SharedChannel to the worker, which makes the component
// the same way the host would (a plugin kind, or an imported FMU) and answers. A worker that dies
// (a signal, an exit) or does not answer within the call time-out fails that call and every later
// one with Status::fatal, naming the call, the signal or the time-out, and the last doStep's t and h;
// the worker is then killed and reaped, so none is left behind.
//
// While stepping (after exitInitialization, before terminate) a set call is not sent on its own:
// it travels with the next call, and doStep's answer brings the outputs along, so that a step's
// exchange (gets, sets, doStep) is one round trip. A deferred set that fails fails the call it
// travelled with, its message saying so; before stepping, sets go at once (a parameter the
// component refuses is named where the scenario sets it).
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mechsim/component.hpp"
#include "mechsim/fmi/import/imported_fmu.hpp"
#include "shared_channel.hpp"
#include "worker_protocol.hpp"

namespace mechsim::host {

struct WorkerTarget {
  enum class Source { plugin, fmu } source = Source::plugin;
  std::filesystem::path file;  // the plugin library or the FMU
  std::string name;            // the plugin's kind, or the FMU's instance name
};

class IsolatedComponent final : public Component {
 public:
  // Starts the worker and reads the component's info; throws std::runtime_error saying why the
  // component could not be made there. `callTimeout` 0: wait as long as a call takes (a dead
  // worker is still noticed). `log` gets an FMU's logger messages, after the call that logged them.
  static std::shared_ptr<Component> start(const WorkerTarget& target, double callTimeout, const fmi::FmuLog& log = {});
  ~IsolatedComponent() override;

  const ComponentInfo& info() const noexcept override { return info_; }
  Status setReal(const ValueRef* refs, std::size_t count, const double* values) noexcept override;
  Status getReal(const ValueRef* refs, std::size_t count, double* values) noexcept override;
  Status setInt64(const ValueRef* refs, std::size_t count, const std::int64_t* values) noexcept override;
  Status getInt64(const ValueRef* refs, std::size_t count, std::int64_t* values) noexcept override;
  Status setBoolean(const ValueRef* refs, std::size_t count, const bool* values) noexcept override;
  Status getBoolean(const ValueRef* refs, std::size_t count, bool* values) noexcept override;
  Status setString(const ValueRef* refs, std::size_t count, const char* const* values) noexcept override;
  Status getString(const ValueRef* refs, std::size_t count, const char** values) noexcept override;
  Status enterInitialization(double tolerance, double startTime, double stopTime) noexcept override;
  Status exitInitialization() noexcept override;
  Status doStep(double currentTime, double stepSize) noexcept override;
  Status terminate() noexcept override;
  Status saveState(ComponentState& state) noexcept override;
  Status restoreState(const ComponentState& state) noexcept override;
  const std::string& lastMessage() const noexcept override { return message_; }

 private:
  IsolatedComponent(SharedChannel channel, pid_t pid, double callTimeout, fmi::FmuLog log, std::string instance);

  // Posts the request `args` writes, waits for the answer and lets `results` read it if the call
  // succeeded. Any failure of the worker or the channel is Status::fatal.
  template <class Args, class Results>
  Status call(worker::Call c, Args args, Results results) noexcept;
  template <class Args>
  Status call(worker::Call c, Args args) noexcept;
  bool awaitAnswer(worker::Call c);
  // Ends the worker (SIGKILL) and reaps it, if it is still there.
  void kill() noexcept;
  // The worker is gone: `why` names it, with the call and the last step.
  void lost(worker::Call c, const std::string& why);

  // Appends a set call to the next request (while stepping), else makes it at once.
  template <class Args>
  Status set(worker::Call c, Args args) noexcept;
  template <class T>
  Status setNumbers(worker::Call c, const ValueRef* refs, std::size_t count, const T* values) noexcept;
  template <class T>
  Status getNumbers(worker::Call c, const ValueRef* refs, std::size_t count, T* values) noexcept;

  // The values of one group of worker::PrefetchedVariables, as doStep's answer brought them.
  template <class T>
  struct Prefetched {
    std::unordered_map<ValueRef, std::size_t> index;  // reference -> position in values
    std::vector<T> values;
    bool valid = false;  // since the last doStep, no call but gets
    // Copies the values of `refs` if every one was prefetched.
    bool read(const ValueRef* refs, std::size_t count, T* out) const;
  };
  void invalidatePrefetched() noexcept;
  // Reads doStep's results.
  void readPrefetched(worker::MessageReader& r);

  SharedChannel channel_;
  pid_t pid_;
  bool reaped_ = false;
  std::optional<std::string> gone_;  // why the worker is gone, once it is
  std::chrono::duration<double> callTimeout_;
  fmi::FmuLog log_;
  std::string instance_;  // for the FMU's log messages
  ComponentInfo info_;
  std::string message_;
  std::vector<std::string> texts_;  // getString's answer, until the next call
  std::optional<std::pair<double, double>> lastStep_;  // t, h of the last doStep
  bool stepping_ = false;             // sets are deferred
  std::uint64_t deferredSets_ = 0;    // set calls written at the head of the next request
  std::size_t deferredBytes_ = 0;     // where the next request's own call starts (0: none deferred)
  Prefetched<double> reals_;
  Prefetched<std::int64_t> integers_;
  Prefetched<bool> booleans_;
};

}  // namespace mechsim::host
