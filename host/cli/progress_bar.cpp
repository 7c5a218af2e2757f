#include "progress_bar.hpp"

#include <unistd.h>

#include <cstdio>

namespace mechsim::cli {

std::function<void(double)> progressBar() {
  if (!isatty(STDERR_FILENO)) return {};
  return [](double fraction) {
    constexpr int kWidth = 40;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(stderr, "\r[%.*s%*s] %3d%%", filled, "########################################", kWidth - filled, "",
                 static_cast<int>(fraction * 100.0 + 0.5));
    if (fraction >= 1.0) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

}  // namespace mechsim::cli
