#pragma once
// What an imported FMU instance is, whatever its FMI version: its files, its variable table, the
// phase it is in, and what its logger said. fmu3_component.cpp / fmu2_component.cpp make the calls.
//
// Phases and the Component calls each admits (anything else is refused before it reaches the FMU, so
// the FMU only sees calls its state machine allows, FMI 3.0 §2.3 / FMI 2.0 §4.2.4):
//   instantiated    set, enterInitialization
//   initialization  set, get, exitInitialization
//   stepping        set, get, doStep, terminate, saveState, restoreState
//   stepFailed      get, terminate, restoreState      (FMI 2.0 after a discarded doStep)
//   error           get, restoreState, terminate (no FMI call: the standard allows none)
//   fatal           terminate (no FMI call); the instance is not even freed, as the standard says
//   terminated      get
// (set and get: any of the typed pairs, setReal/getReal ... setString/getString.)
#include <string>

#include "mechsim/component.hpp"
#include "mechsim/fmi/import/imported_fmu.hpp"
#include "mechsim/fmi/import/temporary_folder.hpp"
#include "shared_object.hpp"

namespace mechsim::fmi {

class FmuComponent : public Component {
 public:
  struct Context {
    std::string fmu;  // the file, for messages
    std::string instanceName;
    FmuLog log;
    bool guardCalls = true;  // ImportOptions::guardCalls
  };

  const ComponentInfo& info() const noexcept override { return description_.info; }
  const std::string& lastMessage() const noexcept override { return message_; }

  // The FMU's logger callback: the message goes to the log, and if its status is warning or worse
  // into the message of the call in progress.
  void logged(int status, const char* category, const char* message) noexcept;

 protected:
  enum Phase : unsigned {
    instantiated = 1, initialization = 2, stepping = 4, stepFailed = 8, error = 16, fatal = 32, terminated = 64
  };
  static constexpr unsigned kReadable = initialization | stepping | stepFailed | error | terminated;
  static constexpr unsigned kSettable = instantiated | initialization | stepping;

  FmuComponent(Context context, FmuDescription description, TemporaryFolder folder, SharedObject binary);

  const SharedObject& binary() const noexcept { return binary_; }
  const std::filesystem::path& folder() const noexcept { return folder_.path(); }
  const Context& context() const noexcept { return context_; }
  const FmuDescription& description() const noexcept { return description_; }

  // True if the phase is one of `allowed` (or calls are not guarded); otherwise the message names the
  // call and the phase.
  bool admit(const char* call, unsigned allowed) noexcept {
    if ((phase_ & allowed) != 0 || !context_.guardCalls) return true;
    outOfOrder(call);
    return false;
  }
  // The outcome of FMI function `function`: its status as a mechsim Status (FMI 2.0's pending is an
  // error), the phase after error or fatal, and the message from what the FMU logged.
  Status finish(const char* function, int fmiStatus) noexcept {
    if (fmiStatus == 0 && pending_.empty()) {
      if (!message_.empty()) message_.clear();
      return Status::ok;
    }
    return outcome(function, fmiStatus);
  }
  Status refuse(const std::string& message) noexcept;
  // NaN and Inf are refused before they reach the FMU, as the Component contract requires (unless
  // calls are not guarded).
  bool finite(const ValueRef* refs, std::size_t count, const double* values) noexcept;
  // True if every reference is a variable of type `a` or `b`; otherwise the message names the first
  // that is not, and its type. (A typed call reaches the FMU only with references of its type.)
  bool ofType(const char* call, const ValueRef* refs, std::size_t count, VariableType a, VariableType b) noexcept;
  // Whether the FMU has variables of type a or b (only those it can set, if `settable`): the get/set
  // functions of a type are resolved only when a variable needs them.
  bool has(VariableType a, VariableType b, bool settable) const noexcept {
    for (const auto& v : description_.info.variables)
      if ((v.type == a || v.type == b) &&
          (!settable || v.causality == Causality::parameter || v.causality == Causality::input))
        return true;
    return false;
  }
  // The variable of value reference `ref`, or null.
  const VariableInfo* variable(ValueRef ref) const noexcept {
    for (const auto& v : description_.info.variables)
      if (v.valueRef == ref) return &v;
    return nullptr;
  }
  // Enumeration values that are none of the items are refused like NaN.
  bool validItems(const char* call, const ValueRef* refs, std::size_t count, const std::int64_t* values) noexcept;
  // The message to throw when instantiation returned NULL.
  std::string instantiationFailed(const char* function) const;
  // "terminate" in the error and fatal phases: the standard allows no call; nothing is left to do.
  bool terminatedWithoutCall() noexcept;

  unsigned phase_ = instantiated;

 private:
  static const char* phaseName(unsigned phase) noexcept;
  void outOfOrder(const char* call) noexcept;
  Status outcome(const char* function, int fmiStatus) noexcept;

  Context context_;
  FmuDescription description_;
  TemporaryFolder folder_;  // declared before the binary: it is removed after the binary is closed
  SharedObject binary_;
  std::string message_;
  std::string pending_;  // warnings and errors logged during the current call
};

// Packs opaque bytes (a serialized FMU state) into ComponentState: the size, then the bytes.
void packState(const unsigned char* bytes, std::size_t size, ComponentState& state);
// The bytes back; false if `state` was not made by packState.
bool unpackState(const ComponentState& state, std::vector<unsigned char>& bytes);

}  // namespace mechsim::fmi
