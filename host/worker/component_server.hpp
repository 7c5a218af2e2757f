#pragma once
// The worker's side of an isolated component: answers the host's calls (worker_protocol.hpp) on
// the component until the host asks it to quit.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mechsim/component.hpp"
#include "shared_channel.hpp"

namespace mechsim::host::worker {

// FMU logger messages of the current call, sent with its answer.
struct LogEntry {
  Status status;
  std::string category, message;
};
class CallLog {
 public:
  void add(LogEntry entry);
  std::vector<LogEntry> take();

 private:
  std::mutex mutex_;  // an FMU may log from threads of its own
  std::vector<LogEntry> entries_;
};

class MessageWriter;
// The log's entries (count; status, category, message each), taking them out of `log`.
void writeLog(MessageWriter& w, CallLog& log);

// `component` is null if it could not be made: `failure` says why, as the answer to the first call.
// Returns the process's exit status.
int serveComponent(SharedChannel& channel, std::shared_ptr<Component> component, const std::string& failure,
                   CallLog& log);

}  // namespace mechsim::host::worker
