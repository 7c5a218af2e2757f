#include "shared_object.hpp"

#include <dlfcn.h>

namespace mechsim::fmi {

SharedObject::SharedObject(const std::string& file, std::string label) : label_(std::move(label)) {
  handle_ = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) throw FmuError(label_ + " cannot be loaded: " + dlerror());
}

SharedObject::SharedObject(SharedObject&& other) noexcept : handle_(other.handle_), label_(std::move(other.label_)) {
  other.handle_ = nullptr;
}

SharedObject::~SharedObject() {
  if (handle_ != nullptr) dlclose(handle_);
}

void* SharedObject::symbol(const char* name) const {
  void* address = dlsym(handle_, name);
  if (address == nullptr) throw FmuError(label_ + " does not export the FMI function '" + name + "'");
  return address;
}

}  // namespace mechsim::fmi
