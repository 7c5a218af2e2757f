#pragma once
// A one-line progress bar on stderr, drawn only when stderr is a terminal.
#include <functional>

namespace mechsim::cli {

// A callback for RunOptions::progress, or an empty function when stderr is not a terminal.
std::function<void(double)> progressBar();

}  // namespace mechsim::cli
