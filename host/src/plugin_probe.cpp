#include "plugin_probe.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>

#include "mechsim/host/plugin_loader.hpp"

namespace mechsim::host {

namespace {

// In the child: the load, its outcome on `out`, and _exit (no atexit handlers of the parent run).
[[noreturn]] void loadAndReport(const std::filesystem::path& file, int out) {
  std::string message;
  try {
    Plugin::load(file);
    _exit(0);
  } catch (const std::exception& e) {
    message = e.what();
  } catch (...) {
    message = "plugin file '" + file.string() + "': loading threw an exception that is not a std::exception";
  }
  for (std::size_t done = 0; done < message.size();) {
    const ssize_t n = ::write(out, message.data() + done, message.size() - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  _exit(1);
}

}  // namespace

std::string probePluginInChild(const std::filesystem::path& file, std::chrono::milliseconds timeout) {
  const std::string name = "plugin file '" + file.string() + "'";
  int pipeFds[2];
  if (::pipe(pipeFds) != 0) return name + ": cannot be probed (pipe: " + std::strerror(errno) + ")";
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipeFds[0]);
    ::close(pipeFds[1]);
    return name + ": cannot be probed (fork: " + std::strerror(errno) + ")";
  }
  if (pid == 0) {
    ::close(pipeFds[0]);
    loadAndReport(file, pipeFds[1]);
  }
  ::close(pipeFds[1]);
  // The child's message until it closes the pipe (by exiting), or the time is up.
  std::string message;
  bool timedOut = false;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (char buffer[4096];;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{pipeFds[0], POLLIN, 0};
    const int ready = left.count() > 0 ? ::poll(&p, 1, static_cast<int>(left.count())) : 0;
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) {
      timedOut = ready == 0;
      break;
    }
    const ssize_t n = ::read(pipeFds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    message.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipeFds[0]);
  if (timedOut) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timedOut)
    return name + ": did not finish loading within " + std::to_string(timeout.count()) + " ms (a static initialiser "
           "or the entry point hangs); skipped";
  if (WIFSIGNALED(status))
    return name + ": loading it crashed the probing process (signal " + std::to_string(WTERMSIG(status)) + ", " +
           strsignal(WTERMSIG(status)) + ": a static initialiser or the entry point is broken); skipped";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  return message.empty() ? name + ": the probing process exited with status " + std::to_string(WEXITSTATUS(status))
                         : message;
}

}  // namespace mechsim::host
