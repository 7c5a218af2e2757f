#include "component_server.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <exception>
#include <type_traits>
#include <utility>

#include "worker_protocol.hpp"

namespace mechsim::host::worker {

void CallLog::add(LogEntry entry) {
  const std::lock_guard<std::mutex> lock(mutex_);
  entries_.push_back(std::move(entry));
}

std::vector<LogEntry> CallLog::take() {
  const std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(entries_, {});
}

namespace {

// Values of one type between the request and the component (std::vector<bool> has no data()).
template <class T>
class Values {
 public:
  T* resize(std::size_t n) {
    if (n > capacity_) {
      data_ = std::make_unique<T[]>(n);
      capacity_ = n;
    }
    size_ = n;
    return data_.get();
  }
  T* begin() const { return data_.get(); }
  T* end() const { return data_.get() + size_; }

 private:
  std::unique_ptr<T[]> data_;
  std::size_t capacity_ = 0, size_ = 0;
};

class Server {
 public:
  Server(SharedChannel& channel, Component& component, CallLog& log)
      : channel_(channel), c_(component), log_(log), prefetched_(prefetchedVariables(component.info())) {}

  // Makes the deferred set calls at the head of a request. Returns false if one failed: its answer
  // is then written and the request's call is not to be made.
  bool applyDeferred(MessageReader& r) {
    for (auto n = r.get<std::uint64_t>(); n > 0; --n) {
      const auto call = r.get<Call>();
      const Status s = set(call, r);
      if (s == Status::ok) continue;
      const std::string message = std::string(callName(call)) + ", made before this call: " + c_.lastMessage();
      if (succeeded(s)) {
        if (deferredWarning_.empty()) deferredWarning_ = message;
        continue;
      }
      deferredWarning_.clear();
      answerWith(s, message, [](MessageWriter&) {});
      return false;
    }
    return true;
  }

  // Serves `call`: reads all of its arguments from the request, then writes the answer over it.
  void serve(Call call, MessageReader& r) {
    switch (call) {
      case Call::describe: return answer(Status::ok, [&](MessageWriter& w) { put(w, c_.info()); });
      case Call::setReal:
      case Call::setInt64:
      case Call::setBoolean:
      case Call::setString: return answer(set(call, r));
      case Call::getReal: return get(r, reals_, [&](auto... a) { return c_.getReal(a...); });
      case Call::getInt64: return get(r, integers_, [&](auto... a) { return c_.getInt64(a...); });
      case Call::getBoolean: return get(r, booleans_, [&](auto... a) { return c_.getBoolean(a...); });
      case Call::getString: {
        readRefs(r);
        pointers_.assign(refs_.size(), nullptr);
        const Status s = c_.getString(refs_.data(), refs_.size(), pointers_.data());
        return answer(s, [&](MessageWriter& w) {
          for (const char* text : pointers_) w.text(text);
        });
      }
      case Call::enterInitialization: {
        const auto tolerance = r.get<double>();
        const auto start = r.get<double>();
        const auto stop = r.get<double>();
        return answer(c_.enterInitialization(tolerance, start, stop));
      }
      case Call::exitInitialization: return answer(c_.exitInitialization());
      case Call::doStep: {
        const auto t = r.get<double>();
        const auto h = r.get<double>();
        return answer(c_.doStep(t, h), [&](MessageWriter& w) {
          prefetch(w, prefetched_.reals, reals_, [&](auto... a) { return c_.getReal(a...); });
          prefetch(w, prefetched_.integers, integers_, [&](auto... a) { return c_.getInt64(a...); });
          prefetch(w, prefetched_.booleans, booleans_, [&](auto... a) { return c_.getBoolean(a...); });
        });
      }
      case Call::terminate: return answer(c_.terminate());
      case Call::saveState: {
        ComponentState state;
        const Status s = c_.saveState(state);
        return answer(s, [&](MessageWriter& w) { put(w, state); });
      }
      case Call::restoreState: {
        ComponentState state;
        worker::get(r, state);
        return answer(c_.restoreState(state));
      }
      case Call::quit: break;  // serveComponent's
    }
    throw std::runtime_error("unknown call " + std::to_string(static_cast<std::uint32_t>(call)));
  }

 private:
  // Status, message, the results if the call succeeded, and the call's log. A call that succeeded
  // after a deferred set warned answers with that warning.
  template <class Results = void (*)(MessageWriter&)>
  void answer(Status s, Results results = [](MessageWriter&) {}) {
    if (s == Status::ok && !deferredWarning_.empty()) answerWith(Status::warning, deferredWarning_, results);
    else answerWith(s, s == Status::ok ? std::string() : c_.lastMessage(), results);
    deferredWarning_.clear();
  }
  template <class Results>
  void answerWith(Status s, const std::string& message, Results results) {
    MessageWriter w(channel_);
    w.put(static_cast<std::uint32_t>(s));
    w.text(message);
    if (succeeded(s)) results(w);
    writeLog(w, log_);
    w.finish();
  }

  void readRefs(MessageReader& r) {
    refs_.resize(r.count(sizeof(ValueRef)));
    r.bytes(refs_.data(), refs_.size() * sizeof(ValueRef));
  }

  // A set call, made without answering it.
  Status set(Call call, MessageReader& r) {
    switch (call) {
      case Call::setReal: return setNumbers(r, reals_, [&](auto... a) { return c_.setReal(a...); });
      case Call::setInt64: return setNumbers(r, integers_, [&](auto... a) { return c_.setInt64(a...); });
      case Call::setBoolean: return setNumbers(r, booleans_, [&](auto... a) { return c_.setBoolean(a...); });
      case Call::setString: {
        readRefs(r);
        texts_.resize(refs_.size());
        pointers_.resize(refs_.size());
        for (std::size_t k = 0; k < refs_.size(); ++k) {
          r.text(texts_[k]);
          pointers_[k] = texts_[k].c_str();
        }
        return c_.setString(refs_.data(), refs_.size(), pointers_.data());
      }
      default: throw std::runtime_error(std::string("a deferred call must be a set call, not ") + callName(call));
    }
  }

  template <class T, class Setter>
  Status setNumbers(MessageReader& r, Values<T>& values, Setter call) {
    readRefs(r);
    T* v = values.resize(refs_.size());
    for (std::size_t k = 0; k < refs_.size(); ++k) v[k] = static_cast<T>(r.get<Wire<T>>());
    return call(refs_.data(), refs_.size(), static_cast<const T*>(v));
  }

  // One group of PrefetchedVariables: 1 and the values, or 0 if the getter did not return ok.
  template <class T, class Getter>
  void prefetch(MessageWriter& w, const std::vector<ValueRef>& refs, Values<T>& values, Getter call) {
    T* v = values.resize(refs.size());
    const bool ok = refs.empty() || call(refs.data(), refs.size(), v) == Status::ok;
    w.put<std::uint8_t>(ok ? 1 : 0);
    if (ok)
      for (const T& x : values) w.put(static_cast<Wire<T>>(x));
  }

  template <class T, class Getter>
  void get(MessageReader& r, Values<T>& values, Getter call) {
    readRefs(r);
    T* v = values.resize(refs_.size());
    std::fill(values.begin(), values.end(), T{});
    const Status s = call(refs_.data(), refs_.size(), v);
    answer(s, [&](MessageWriter& w) {
      for (const T& x : values) w.put(static_cast<Wire<T>>(x));
    });
  }

  SharedChannel& channel_;
  Component& c_;
  CallLog& log_;
  const PrefetchedVariables prefetched_;
  std::string deferredWarning_;  // of a deferred set call, for the answer
  std::vector<ValueRef> refs_;
  Values<double> reals_;
  Values<std::int64_t> integers_;
  Values<bool> booleans_;
  std::vector<std::string> texts_;
  std::vector<const char*> pointers_;
};

}  // namespace

void writeLog(MessageWriter& w, CallLog& log) {
  const std::vector<LogEntry> entries = log.take();
  w.put<std::uint64_t>(entries.size());
  for (const auto& e : entries) {
    w.put(static_cast<std::uint32_t>(e.status));
    w.text(e.category);
    w.text(e.message);
  }
}

// An answer without results: at start-up failure, on quit, for a request that could not be served.
void answerAlone(SharedChannel& channel, Status s, const std::string& message, CallLog& log) {
  MessageWriter w(channel);
  w.put(static_cast<std::uint32_t>(s));
  w.text(message);
  writeLog(w, log);
  w.finish();
  channel.post(SharedChannel::Side::worker);
}

int serveComponent(SharedChannel& channel, std::shared_ptr<Component> component, const std::string& failure,
                   CallLog& log) {
  const auto awaitCall = [&] {
    channel.await(SharedChannel::Side::worker, kWorkerSpin, std::chrono::nanoseconds(0), [] { return true; });
  };
  if (!component) {  // the first call, describe, learns why
    awaitCall();
    answerAlone(channel, Status::fatal, failure, log);
    return 1;
  }
  Server server(channel, *component, log);
  for (;;) {
    awaitCall();
    Call call = Call::quit;
    try {
      MessageReader r(channel);
      if (!server.applyDeferred(r)) {
        channel.post(SharedChannel::Side::worker);
        continue;
      }
      call = r.get<Call>();
      if (call == Call::quit) {
        component.reset();  // its destructor runs here (an imported FMU removes its folder)
        answerAlone(channel, Status::ok, "", log);
        return 0;
      }
      server.serve(call, r);
      channel.post(SharedChannel::Side::worker);
    } catch (const std::exception& e) {  // a malformed request, or no memory for its values
      answerAlone(channel, Status::fatal,
                  std::string("the worker process could not serve ") + callName(call) + ": " + e.what(), log);
    }
  }
}

}  // namespace mechsim::host::worker
