#pragma once
// The FMU's resources/ folder, with a trailing '/'.
#include <string>

namespace mechsim::fmi {

// FMI 3.0 passes a native path, FMI 2.0 a file URI (fmuResourceLocation). Without one (null or empty)
// the folder is found from this binary's own file: binaries/<platform>/<id>.so -> resources/.
// Throws std::runtime_error for a URI that is not a local file URI.
std::string resourceFolder(const char* given, bool isUri);

}  // namespace mechsim::fmi
