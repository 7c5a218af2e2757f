#include "arguments.hpp"

#include <cmath>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace mechsim::cli {

void Arguments::fail(const std::string& message) const {
  throw UsageError("mechsim " + command_ + ": " + message + " (see `mechsim " + command_ + " --help`)");
}

bool Arguments::flag(const std::string& name) {
  const auto it = std::find(args_.begin(), args_.end(), name);
  if (it == args_.end()) return false;
  args_.erase(it);
  return true;
}

std::optional<std::string> Arguments::take(const std::string& name) {
  for (std::size_t i = 0; i < args_.size(); ++i) {
    if (args_[i] == name) {
      if (i + 1 == args_.size()) fail("option " + name + " needs a value");
      std::string value = args_[i + 1];
      args_.erase(args_.begin() + static_cast<std::ptrdiff_t>(i), args_.begin() + static_cast<std::ptrdiff_t>(i + 2));
      return value;
    }
    if (args_[i].rfind(name + "=", 0) == 0) {
      std::string value = args_[i].substr(name.size() + 1);
      args_.erase(args_.begin() + static_cast<std::ptrdiff_t>(i));
      return value;
    }
  }
  return std::nullopt;
}

std::optional<std::string> Arguments::option(const std::string& name, const std::string& alias) {
  std::optional<std::string> value;
  for (;;) {
    auto v = take(name);
    if (!v && !alias.empty()) v = take(alias);
    if (!v) return value;
    value = v;
  }
}

std::vector<std::string> Arguments::options(const std::string& name) {
  std::vector<std::string> values;
  while (auto v = take(name)) values.push_back(*v);
  return values;
}

std::vector<std::string> Arguments::positionals(std::size_t min, std::size_t max, const std::string& what) {
  for (const auto& a : args_)
    if (a.size() > 1 && a[0] == '-') fail("unknown option '" + a + "'");
  if (args_.size() < min) fail("missing " + what);
  if (args_.size() > max) fail("unexpected argument '" + args_[max] + "'");
  return args_;
}

unsigned positiveInteger(const Arguments& a, const std::string& option, const std::string& value) {
  char* end = nullptr;
  const long n = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || n < 1 || n > 1024)
    a.fail(option + " needs a whole number from 1 to 1024, got '" + value + "'");
  return static_cast<unsigned>(n);
}

double positiveNumber(const Arguments& a, const std::string& option, const std::string& value) {
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || errno != 0 || !std::isfinite(x) || !(x > 0))
    a.fail(option + " needs a positive number, got '" + value + "'");
  return x;
}

}  // namespace mechsim::cli
