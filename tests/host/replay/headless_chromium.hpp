#pragma once
// Headless Chromium from Debian, started by the test itself: its own process group, a fresh
// profile folder, no network services; killed by its process group id when it overruns the
// timeout (or the test fails), so that no browser outlives a test.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace mechsim::replay_test {

// The chromium program on PATH, or empty.
std::filesystem::path findChromium();

struct BrowserRun {
  int exitCode = -1;
  bool timedOut = false;
  std::string output;  // stdout (e.g. --dump-dom) and stderr
};

// Runs `chromium --headless ... extra... url` with software WebGL (SwiftShader) and a window of
// 900 × 600 pixels, its profile in `profile` (created fresh).
BrowserRun runChromium(const std::filesystem::path& chromium, const std::vector<std::string>& extra, const std::string& url,
                       const std::filesystem::path& profile, std::chrono::seconds timeout);

}  // namespace mechsim::replay_test
