#include "mechsim/conformance/isolation.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

namespace mechsim::conformance {

namespace {

// The write end of the pipe to the parent while a check runs in a child; -1 otherwise.
int reportFd = -1;

// Records on the pipe: one tag byte ('P' progress, 'R' result), a 32-bit length, the text.
void writeRecord(char tag, const std::string& text) {
  if (reportFd < 0) return;
  const std::uint32_t length = static_cast<std::uint32_t>(text.size());
  std::string record(1, tag);
  record.append(reinterpret_cast<const char*>(&length), sizeof length);
  record += text;
  for (std::size_t done = 0; done < record.size();) {
    const ssize_t n = ::write(reportFd, record.data() + done, record.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

Finding runGuarded(const std::function<Finding()>& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    return failed(std::string("the check was aborted by an exception: ") + e.what());
  } catch (...) {
    return failed("the check was aborted by an unknown exception");
  }
}

std::string whileDoing(const std::string& step) {
  return step.empty() ? std::string() : " while: " + step;
}

}  // namespace

void progress(const std::string& step) { writeRecord('P', step); }

Finding runIsolated(const std::function<Finding()>& body, const IsolationOptions& options) {
  if (!options.fork) return runGuarded(body);

  int fds[2];
  if (::pipe(fds) != 0) return failed(std::string("cannot create a pipe: ") + std::strerror(errno));
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);  // no buffered output may be written twice, by parent and child
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return failed(std::string("cannot fork: ") + std::strerror(errno));
  }
  if (child == 0) {
    ::close(fds[0]);
    reportFd = fds[1];
    ::alarm(options.timeoutSeconds);
    const Finding f = runGuarded(body);
    writeRecord('R', std::string(1, static_cast<char>('0' + static_cast<int>(f.verdict))) + f.message);
    std::fflush(nullptr);
    ::_exit(0);  // skip atexit handlers and static destructors that belong to the parent
  }

  ::close(fds[1]);
  std::string data, lastStep;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    data.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }

  bool haveResult = false;
  Finding result;
  for (std::size_t at = 0; at + 1 + sizeof(std::uint32_t) <= data.size();) {
    const char tag = data[at];
    std::uint32_t length = 0;
    std::memcpy(&length, data.data() + at + 1, sizeof length);
    at += 1 + sizeof length;
    if (at + length > data.size()) break;
    const std::string text = data.substr(at, length);
    at += length;
    if (tag == 'P') lastStep = text;
    if (tag == 'R' && !text.empty()) {
      haveResult = true;
      result = {static_cast<Verdict>(text[0] - '0'), text.substr(1)};
    }
  }

  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGALRM)
      return failed("timed out after " + std::to_string(options.timeoutSeconds) + " s" + whileDoing(lastStep));
    return failed("crashed with signal " + std::to_string(sig) + " (" + strsignal(sig) + ")" + whileDoing(lastStep));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return failed("the check process exited with code " + std::to_string(WEXITSTATUS(status)) +
                  " (see the sanitizer or abort report on stderr)" + whileDoing(lastStep));
  if (!haveResult) return failed("the check process ended without a result" + whileDoing(lastStep));
  return result;
}

}  // namespace mechsim::conformance
