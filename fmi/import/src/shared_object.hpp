#pragma once
// An FMU's binary, dlopened (RTLD_NOW | RTLD_LOCAL: a missing symbol fails at load, and two FMUs of
// the same modelIdentifier do not see each other's symbols), closed when the object is destroyed.
#include <string>

#include "mechsim/fmi/import/fmu_error.hpp"

namespace mechsim::fmi {

class SharedObject {
 public:
  // `label` names the binary in messages ("FMU 'x.fmu': binary binaries/x86_64-linux/x.so").
  SharedObject(const std::string& file, std::string label);
  ~SharedObject();
  SharedObject(SharedObject&& other) noexcept;
  SharedObject& operator=(SharedObject&&) = delete;
  SharedObject(const SharedObject&) = delete;
  SharedObject& operator=(const SharedObject&) = delete;

  // The function `name`, whose type is F; throws FmuError naming the binary and the function if the
  // binary does not export it.
  template <class F>
  F* function(const char* name) const {
    return reinterpret_cast<F*>(symbol(name));
  }

 private:
  void* symbol(const char* name) const;

  void* handle_ = nullptr;
  std::string label_;
};

}  // namespace mechsim::fmi
