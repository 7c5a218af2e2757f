#pragma once
// Factories for a plugin's descriptor: construction may throw (it allocates the variable table),
// the contract's factories may not, so a failure becomes nullptr.
#include <memory>

#include "mechsim/plugin.hpp"

namespace mechsim::sdk {

template <class T>
Component* createComponent() noexcept {
  try {
    return new T();
  } catch (...) {
    return nullptr;
  }
}

template <class T>
Mechanism* createMechanism() noexcept {
  try {
    return new T();
  } catch (...) {
    return nullptr;
  }
}

// The same for a plugin that keeps its component classes out of its headers and offers a function
// that makes one (e.g. std::unique_ptr<Component> makePlantComponent()).
template <std::unique_ptr<Component> (*make)()>
Component* createComponentWith() noexcept {
  try {
    return make().release();
  } catch (...) {
    return nullptr;
  }
}

template <std::unique_ptr<Mechanism> (*make)()>
Mechanism* createMechanismWith() noexcept {
  try {
    return make().release();
  } catch (...) {
    return nullptr;
  }
}

// The descriptor entry of a component class that declares `kKind` and `kDescription`.
template <class T>
constexpr ComponentKind componentKind() noexcept {
  return {T::kKind, T::kDescription, &createComponent<T>};
}

}  // namespace mechsim::sdk
