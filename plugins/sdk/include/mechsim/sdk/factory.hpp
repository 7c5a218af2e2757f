#pragma once
// Factories for a plugin's descriptor: construction may throw (it allocates the variable table),
// the contract's factories may not, so a failure becomes nullptr.
#include <memory>

#include "mechsim/plugin.hpp"

namespace mechsim::sdk {

// `make()`, or nullptr if it throws.
template <class Product, class Make>
Product* createOrNull(Make make) noexcept {
  try {
    return make();
  } catch (...) {
    return nullptr;
  }
}

template <class T>
Component* createComponent() noexcept {
  return createOrNull<Component>([] { return new T(); });
}

template <class T>
Mechanism* createMechanism() noexcept {
  return createOrNull<Mechanism>([] { return new T(); });
}

// The descriptor entry of a component class that declares `kKind` and `kDescription`.
template <class T>
constexpr ComponentKind componentKind() noexcept {
  return {T::kKind, T::kDescription, &createComponent<T>};
}

}  // namespace mechsim::sdk
