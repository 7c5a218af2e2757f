#pragma once
// How an output depends on the inputs at the same instant (direct feedthrough), declared with every
// output: `sdk::dependsOn({u0, u1})` or `sdk::stateOnly`. There is no default and `{}` does not
// compile: an output left without dependencies that does follow an input would be read by the host
// one step late, or close an algebraic loop nobody sees (the conformance kit's feedthrough check
// catches such a plugin at run time; this catches it when it is written).
#include <utility>
#include <vector>

#include "mechsim/variable.hpp"

namespace mechsim::sdk {

class Feedthrough {
 public:
  Feedthrough() = delete;
  // The inputs the output depends on; empty for a state-only output.
  static Feedthrough on(std::vector<ValueRef> inputs) { return Feedthrough(std::move(inputs)); }
  const std::vector<ValueRef>& inputs() const noexcept { return inputs_; }

 private:
  explicit Feedthrough(std::vector<ValueRef> inputs) : inputs_(std::move(inputs)) {}
  std::vector<ValueRef> inputs_;
};

// The output follows these inputs without a step in between.
inline Feedthrough dependsOn(std::vector<ValueRef> inputs) { return Feedthrough::on(std::move(inputs)); }
// The output is a function of the state (and parameters) only: no input reaches it before a step.
inline const Feedthrough stateOnly = Feedthrough::on({});

}  // namespace mechsim::sdk
