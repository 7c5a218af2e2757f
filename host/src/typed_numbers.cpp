#include "typed_numbers.hpp"


#include "mechsim/host/error.hpp"
#include "mechsim/host/variable_lookup.hpp"

namespace mechsim::host {

namespace {

constexpr std::int64_t kExactLimit = std::int64_t{1} << 53;  // every integer up to here is a double

bool* booleans(TypedScratch& s, std::size_t n) {
  if (s.booleanSize < n) {
    s.booleans = std::make_unique<bool[]>(n);
    s.booleanSize = n;
  }
  return s.booleans.get();
}

}  // namespace

Status readNumbers(Component& c, VariableType type, const std::vector<ValueRef>& refs, double* values,
                   TypedScratch& scratch) {
  const std::size_t n = refs.size();
  switch (type) {
    case VariableType::float64: return c.getReal(refs.data(), n, values);
    case VariableType::int64:
    case VariableType::enumeration: {
      scratch.integers.resize(n);
      const Status s = c.getInt64(refs.data(), n, scratch.integers.data());
      if (!succeeded(s)) return s;
      for (std::size_t k = 0; k < n; ++k) {
        const std::int64_t x = scratch.integers[k];
        if (x > kExactLimit || x < -kExactLimit)
          throw HostError("Int64 '" + findVariable(c.info(), refs[k])->name + "' of kind " + c.info().kind + " = " +
                          std::to_string(x) + " is beyond 2^53, which the host cannot carry exactly");
        values[k] = static_cast<double>(x);
      }
      return s;
    }
    case VariableType::boolean: {
      bool* b = booleans(scratch, n);
      const Status s = c.getBoolean(refs.data(), n, b);
      for (std::size_t k = 0; k < n && succeeded(s); ++k) values[k] = b[k] ? 1.0 : 0.0;
      return s;
    }
    case VariableType::string: break;
  }
  throw HostError(std::string("the host exchanges no ") + toString(type) + " values");
}

Status writeNumbers(Component& c, VariableType type, const std::vector<ValueRef>& refs, const double* values,
                    TypedScratch& scratch) {
  const std::size_t n = refs.size();
  switch (type) {
    case VariableType::float64: return c.setReal(refs.data(), n, values);
    case VariableType::int64:
    case VariableType::enumeration:
      // Only an output of the same type fills the slot, so the value is a whole number.
      scratch.integers.resize(n);
      for (std::size_t k = 0; k < n; ++k) scratch.integers[k] = static_cast<std::int64_t>(values[k]);
      return c.setInt64(refs.data(), n, scratch.integers.data());
    case VariableType::boolean: {
      bool* b = booleans(scratch, n);
      for (std::size_t k = 0; k < n; ++k) b[k] = values[k] != 0.0;
      return c.setBoolean(refs.data(), n, b);
    }
    case VariableType::string: break;
  }
  throw HostError(std::string("the host exchanges no ") + toString(type) + " values");
}

}  // namespace mechsim::host
