#pragma once
// The master carries every exchanged and recorded value as a double: Float64 as is, Int64 and
// Enumeration values (exact up to 2^53 in magnitude; a larger one is refused) and Boolean as 0/1.
// These calls read and write one batch of same-typed variables through the get/set pair of its type.
#include <cstdint>
#include <memory>
#include <vector>

#include "mechsim/component.hpp"

namespace mechsim::host {

// Conversion buffers, one per thread that exchanges (they grow to the largest batch and stay).
struct TypedScratch {
  std::vector<std::int64_t> integers;
  std::unique_ptr<bool[]> booleans;
  std::size_t booleanSize = 0;
};

// Status of the component call; throws HostError naming the variable for an Int64 beyond 2^53.
Status readNumbers(Component& c, VariableType type, const std::vector<ValueRef>& refs, double* values,
                   TypedScratch& scratch);
Status writeNumbers(Component& c, VariableType type, const std::vector<ValueRef>& refs, const double* values,
                    TypedScratch& scratch);

}  // namespace mechsim::host
