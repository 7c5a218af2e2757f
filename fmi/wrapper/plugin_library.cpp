#include "plugin_library.hpp"

#include <dlfcn.h>

#include <stdexcept>

namespace mechsim::fmi {

namespace {

void* open(const std::string& file) {
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw std::runtime_error("cannot load '" + file + "': " + dlerror());
  return handle;
}

}  // namespace

PluginLibrary::PluginLibrary(const std::string& folder, const FmuManifest& manifest) {
  try {
    for (const auto& library : manifest.libraries) handles_.push_back(open(folder + library));
    const std::string plugin = folder + manifest.plugin;
    handles_.push_back(open(plugin));
    // MECHSIM_EXPORT_PLUGIN (a Boost.DLL alias) exports a variable that holds the entry function.
    auto* alias = reinterpret_cast<PluginEntry* const*>(dlsym(handles_.back(), "mechsim_plugin"));
    PluginEntry* entry = alias ? *alias : nullptr;
    if (entry == nullptr) throw std::runtime_error("'" + plugin + "' has no 'mechsim_plugin' entry point");
    descriptor_ = entry();
    if (descriptor_ == nullptr) throw std::runtime_error("'" + plugin + "': entry point returned no descriptor");
    if (descriptor_->abiMajor != kAbiMajor)
      throw std::runtime_error("'" + plugin + "': plugin ABI version " + std::to_string(descriptor_->abiMajor) +
                               " differs from this FMU binary's " + std::to_string(kAbiMajor));
    for (std::uint32_t i = 0; i < descriptor_->kindCount && kind_ == nullptr; ++i)
      if (manifest.kind == descriptor_->kinds[i].name) kind_ = &descriptor_->kinds[i];
    if (kind_ == nullptr) throw std::runtime_error("'" + plugin + "' has no component kind '" + manifest.kind + "'");
  } catch (...) {
    for (auto h = handles_.rbegin(); h != handles_.rend(); ++h) dlclose(*h);
    throw;
  }
}

PluginLibrary::~PluginLibrary() {
  for (auto h = handles_.rbegin(); h != handles_.rend(); ++h) dlclose(*h);
}

std::unique_ptr<Component> PluginLibrary::create() const {
  std::unique_ptr<Component> component(kind_->create());
  if (!component) throw std::runtime_error(std::string("the factory of kind '") + kind_->name + "' returned no instance");
  return component;
}

}  // namespace mechsim::fmi
