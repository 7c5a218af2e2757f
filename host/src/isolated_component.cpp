#include "isolated_component.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace mechsim::host {

namespace fs = std::filesystem;
using worker::Call;
using worker::MessageReader;
using worker::MessageWriter;

namespace {

// How often a waiting host looks whether the worker is still alive (and the time-out is up).
constexpr std::chrono::milliseconds kLivenessSlice{10};
// A request starts with the count of the set calls deferred to it.
constexpr std::size_t kDeferredCountBytes = sizeof(std::uint64_t);

// Next to the running program (an installed mechsim), else the one this build made.
fs::path workerProgram() {
  std::error_code ec;
  const fs::path beside = fs::read_symlink("/proc/self/exe", ec).parent_path() / "mechsim-worker";
  if (!ec && ::access(beside.c_str(), X_OK) == 0) return beside;
  const fs::path built = MECHSIM_WORKER_BINARY;
  if (::access(built.c_str(), X_OK) == 0) return built;
  throw std::runtime_error("the worker program that runs isolated components was found neither at '" +
                           beside.string() + "' nor at '" + built.string() + "' (it is built with mechsim)");
}

std::string signalName(int signal) {
  const char* abbreviation = ::sigabbrev_np(signal);
  return abbreviation != nullptr ? std::string("SIG") + abbreviation : "signal " + std::to_string(signal);
}

std::string endOf(int status) {
  if (WIFSIGNALED(status))
    return "died of " + signalName(WTERMSIG(status)) + " (" + ::strsignal(WTERMSIG(status)) + ")";
  return "exited with status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

std::shared_ptr<Component> IsolatedComponent::start(const WorkerTarget& target, double callTimeout,
                                                   const fmi::FmuLog& log) {
  const fs::path program = workerProgram();
  SharedChannel channel = SharedChannel::create();
  // Everything the child needs is ready before fork: between fork and exec it may only make
  // async-signal-safe calls (the host may have threads).
  const std::string fd = std::to_string(channel.fd());
  const std::string source = target.source == WorkerTarget::Source::plugin ? "plugin" : "fmu";
  const std::string file = target.file.string();
  const char* argv[] = {program.c_str(), fd.c_str(), source.c_str(), file.c_str(), target.name.c_str(), nullptr};
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start its worker process (fork: ") + std::strerror(errno) + ")");
  if (pid == 0) {
    // The worker inherits the standard streams and the channel, no other descriptor of the host's
    // (an open CSV, another worker's channel). A kernel without close_range (before 5.11) lets the
    // others through, which only keeps them open longer.
    ::close_range(3, ~0u, CLOSE_RANGE_CLOEXEC);
    ::fcntl(channel.fd(), F_SETFD, 0);
    // The worker ends with the host (with the thread that started it, precisely: the master
    // builds its diagram on the thread that runs it).
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);
    ::execv(argv[0], const_cast<char* const*>(argv));
    ::_exit(127);
  }
  std::shared_ptr<IsolatedComponent> c(new IsolatedComponent(std::move(channel), pid, callTimeout, log, target.name));
  const Status s = c->call(Call::describe, [](MessageWriter&) {}, [&](MessageReader& r) { c->info_ = worker::getInfo(r); });
  if (!succeeded(s)) throw std::runtime_error(c->message_);
  const worker::PrefetchedVariables prefetched = worker::prefetchedVariables(c->info_);
  auto indexOf = [](const std::vector<ValueRef>& refs, auto& group) {
    for (std::size_t k = 0; k < refs.size(); ++k) group.index.emplace(refs[k], k);
    group.values.resize(refs.size());
  };
  indexOf(prefetched.reals, c->reals_);
  indexOf(prefetched.integers, c->integers_);
  indexOf(prefetched.booleans, c->booleans_);
  return c;
}

IsolatedComponent::IsolatedComponent(SharedChannel channel, pid_t pid, double callTimeout, fmi::FmuLog log,
                                     std::string instance)
    : channel_(std::move(channel)), pid_(pid), callTimeout_(callTimeout), log_(std::move(log)),
      instance_(std::move(instance)) {}

IsolatedComponent::~IsolatedComponent() {
  if (!gone_) call(Call::quit, [](MessageWriter&) {});  // the component's destructor runs in the worker
  kill();
}

void IsolatedComponent::kill() noexcept {
  if (reaped_) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  reaped_ = true;
}

void IsolatedComponent::lost(Call c, const std::string& why) {
  std::ostringstream os;
  os.precision(10);
  os << "its worker process (pid " << pid_ << ") " << why << " during " << worker::callName(c);
  if (lastStep_ && c != Call::doStep)
    os << "; its last step was doStep at t = " << lastStep_->first << " s with h = " << lastStep_->second << " s";
  gone_ = os.str();
}

bool IsolatedComponent::awaitAnswer(Call c) {
  using Clock = std::chrono::steady_clock;
  const bool timed = callTimeout_.count() > 0;
  const auto deadline = timed ? Clock::now() + std::chrono::duration_cast<Clock::duration>(callTimeout_) : Clock::time_point::max();
  const auto slice = timed ? std::min<std::chrono::nanoseconds>(kLivenessSlice,
                                                                std::chrono::duration_cast<std::chrono::nanoseconds>(callTimeout_))
                           : std::chrono::nanoseconds(kLivenessSlice);
  return channel_.await(SharedChannel::Side::host, worker::kHostSpin, slice, [&] {
    int status = 0;
    const pid_t ended = ::waitpid(pid_, &status, WNOHANG);
    if (ended == pid_ || (ended < 0 && errno == ECHILD)) {  // ECHILD: SIGCHLD ignored, so no status is kept
      reaped_ = true;
      lost(c, ended == pid_ ? endOf(status) : "ended");
      return false;
    }
    if (Clock::now() < deadline) return true;
    kill();
    std::ostringstream os;
    os << "gave no answer after " << callTimeout_.count() << " s (the call time-out) and was killed";
    lost(c, os.str());
    return false;
  });
}

template <class T>
bool IsolatedComponent::Prefetched<T>::read(const ValueRef* refs, std::size_t count, T* out) const {
  if (!valid) return false;
  for (std::size_t k = 0; k < count; ++k) {
    const auto at = index.find(refs[k]);
    if (at == index.end()) return false;
    out[k] = values[at->second];
  }
  return true;
}

void IsolatedComponent::invalidatePrefetched() noexcept { reals_.valid = integers_.valid = booleans_.valid = false; }

void IsolatedComponent::readPrefetched(MessageReader& r) {
  auto group = [&](auto& g) {
    using T = typename std::decay_t<decltype(g.values)>::value_type;
    g.valid = r.get<std::uint8_t>() == 1;
    if (g.valid)
      for (std::size_t k = 0; k < g.values.size(); ++k) g.values[k] = static_cast<T>(r.get<worker::Wire<T>>());  // vector<bool>: no T&
  };
  group(reals_);
  group(integers_);
  group(booleans_);
}

template <class Args, class Results>
Status IsolatedComponent::call(Call c, Args args, Results results) noexcept {
  const bool get = c == Call::getReal || c == Call::getInt64 || c == Call::getBoolean || c == Call::getString;
  if (!get) invalidatePrefetched();
  try {
    if (!gone_) {
      MessageWriter w(channel_, deferredSets_ > 0 ? deferredBytes_ : kDeferredCountBytes);
      w.put(c);
      args(w);
      w.finish();
      std::memcpy(channel_.reserve(kDeferredCountBytes), &deferredSets_, kDeferredCountBytes);
      deferredSets_ = 0;
      channel_.post(SharedChannel::Side::host);
      if (awaitAnswer(c)) {
        MessageReader r(channel_);
        const auto status = r.get<std::uint32_t>();
        const Status s = status <= static_cast<std::uint32_t>(Status::fatal) ? static_cast<Status>(status) : Status::fatal;
        r.text(message_);
        if (succeeded(s)) results(r);
        for (std::size_t n = r.count(20); n > 0; --n) {
          const auto logged = static_cast<Status>(r.get<std::uint32_t>());
          const std::string category = r.text(), text = r.text();
          if (log_) log_(fmi::FmuLogMessage{instance_, logged, category, text});
        }
        return s;
      }
    }
  } catch (const std::exception& e) {  // no memory for the message, or a malformed answer
    kill();
    lost(c, std::string("could not be reached (") + e.what() + ") and was killed");
  }
  message_ = *gone_;
  return Status::fatal;
}

template <class Args>
Status IsolatedComponent::call(Call c, Args args) noexcept {
  return call(c, args, [](MessageReader&) {});
}

template <class Args>
Status IsolatedComponent::set(Call c, Args args) noexcept {
  if (!stepping_ || gone_) return call(c, args);
  invalidatePrefetched();
  try {
    MessageWriter w(channel_, deferredSets_ > 0 ? deferredBytes_ : kDeferredCountBytes);
    w.put(c);
    args(w);
    deferredBytes_ = w.size();
    ++deferredSets_;
    return Status::ok;
  } catch (const std::exception& e) {  // no memory for the values
    kill();
    lost(c, std::string("could not be reached (") + e.what() + ") and was killed");
    message_ = *gone_;
    return Status::fatal;
  }
}

template <class T>
Status IsolatedComponent::setNumbers(Call c, const ValueRef* refs, std::size_t count, const T* values) noexcept {
  return set(c, [&](MessageWriter& w) {
    w.put<std::uint64_t>(count);
    w.bytes(refs, count * sizeof(ValueRef));
    if constexpr (std::is_same_v<T, worker::Wire<T>>) {
      w.bytes(values, count * sizeof(T));
    } else {
      for (std::size_t k = 0; k < count; ++k) w.put(static_cast<worker::Wire<T>>(values[k]));
    }
  });
}

template <class T>
Status IsolatedComponent::getNumbers(Call c, const ValueRef* refs, std::size_t count, T* values) noexcept {
  const Prefetched<T>& prefetched = [&]() -> const Prefetched<T>& {
    if constexpr (std::is_same_v<T, double>) return reals_;
    else if constexpr (std::is_same_v<T, bool>) return booleans_;
    else return integers_;
  }();
  if (prefetched.read(refs, count, values)) return Status::ok;
  return call(
      c,
      [&](MessageWriter& w) {
        w.put<std::uint64_t>(count);
        w.bytes(refs, count * sizeof(ValueRef));
      },
      [&](MessageReader& r) {
        if constexpr (std::is_same_v<T, worker::Wire<T>>) {
          r.bytes(values, count * sizeof(T));
        } else {
          for (std::size_t k = 0; k < count; ++k) values[k] = static_cast<T>(r.get<worker::Wire<T>>());
        }
      });
}

Status IsolatedComponent::setReal(const ValueRef* refs, std::size_t count, const double* values) noexcept {
  return setNumbers(Call::setReal, refs, count, values);
}
Status IsolatedComponent::getReal(const ValueRef* refs, std::size_t count, double* values) noexcept {
  return getNumbers(Call::getReal, refs, count, values);
}
Status IsolatedComponent::setInt64(const ValueRef* refs, std::size_t count, const std::int64_t* values) noexcept {
  return setNumbers(Call::setInt64, refs, count, values);
}
Status IsolatedComponent::getInt64(const ValueRef* refs, std::size_t count, std::int64_t* values) noexcept {
  return getNumbers(Call::getInt64, refs, count, values);
}
Status IsolatedComponent::setBoolean(const ValueRef* refs, std::size_t count, const bool* values) noexcept {
  return setNumbers(Call::setBoolean, refs, count, values);
}
Status IsolatedComponent::getBoolean(const ValueRef* refs, std::size_t count, bool* values) noexcept {
  return getNumbers(Call::getBoolean, refs, count, values);
}

Status IsolatedComponent::setString(const ValueRef* refs, std::size_t count, const char* const* values) noexcept {
  return set(Call::setString, [&](MessageWriter& w) {
    w.put<std::uint64_t>(count);
    w.bytes(refs, count * sizeof(ValueRef));
    for (std::size_t k = 0; k < count; ++k) w.text(values[k]);
  });
}

Status IsolatedComponent::getString(const ValueRef* refs, std::size_t count, const char** values) noexcept {
  return call(
      Call::getString,
      [&](MessageWriter& w) {
        w.put<std::uint64_t>(count);
        w.bytes(refs, count * sizeof(ValueRef));
      },
      [&](MessageReader& r) {
        texts_.resize(count);
        for (std::size_t k = 0; k < count; ++k) {
          r.text(texts_[k]);
          values[k] = texts_[k].c_str();
        }
      });
}

Status IsolatedComponent::enterInitialization(double tolerance, double startTime, double stopTime) noexcept {
  return call(Call::enterInitialization, [&](MessageWriter& w) {
    w.put(tolerance);
    w.put(startTime);
    w.put(stopTime);
  });
}

Status IsolatedComponent::exitInitialization() noexcept {
  const Status s = call(Call::exitInitialization, [](MessageWriter&) {});
  stepping_ = succeeded(s);
  return s;
}

Status IsolatedComponent::doStep(double currentTime, double stepSize) noexcept {
  lastStep_.emplace(currentTime, stepSize);
  return call(
      Call::doStep,
      [&](MessageWriter& w) {
        w.put(currentTime);
        w.put(stepSize);
      },
      [&](MessageReader& r) { readPrefetched(r); });
}

Status IsolatedComponent::terminate() noexcept {
  stepping_ = false;
  return call(Call::terminate, [](MessageWriter&) {});
}

Status IsolatedComponent::saveState(ComponentState& state) noexcept {
  return call(Call::saveState, [](MessageWriter&) {}, [&](MessageReader& r) { worker::get(r, state); });
}

Status IsolatedComponent::restoreState(const ComponentState& state) noexcept {
  return call(Call::restoreState, [&](MessageWriter& w) { worker::put(w, state); });
}

}  // namespace mechsim::host
