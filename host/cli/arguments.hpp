#pragma once
// Command-line arguments of one `mechsim` command: options are taken out by name, what remains must
// be positional. Misuse throws UsageError (exit code 2).
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mechsim::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  Arguments(std::string command, std::vector<std::string> args)
      : command_(std::move(command)), args_(std::move(args)) {}

  bool help() { return flag("--help") || flag("-h"); }
  bool flag(const std::string& name);
  // The value of `name VALUE` or `name=VALUE`, or nothing; the last one wins.
  std::optional<std::string> option(const std::string& name, const std::string& alias = "");
  // Every value of a repeatable option, in order.
  std::vector<std::string> options(const std::string& name);
  // The remaining arguments; throws on any left-over option and unless min <= count <= max.
  std::vector<std::string> positionals(std::size_t min, std::size_t max, const std::string& what);

  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::optional<std::string> take(const std::string& name);
  std::string command_;
  std::vector<std::string> args_;
};

// A positive integer option value, e.g. --threads.
unsigned positiveInteger(const Arguments& a, const std::string& option, const std::string& value);
// A positive finite number option value, e.g. --fps, --call-timeout (seconds).
double positiveNumber(const Arguments& a, const std::string& option, const std::string& value);

}  // namespace mechsim::cli
