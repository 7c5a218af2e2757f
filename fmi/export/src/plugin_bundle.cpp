#include "mechsim/fmi/plugin_bundle.hpp"

#include <dlfcn.h>
#include <link.h>

#include <set>
#include <stdexcept>
#include <string>

namespace mechsim::fmi {

namespace {

std::vector<std::string> neededOf(const link_map* library) {
  const char* strings = nullptr;
  for (const ElfW(Dyn)* d = library->l_ld; d->d_tag != DT_NULL; ++d)
    if (d->d_tag == DT_STRTAB) {
      // The dynamic linker relocates DT_STRTAB in place on most targets; add the base if it did not.
      ElfW(Addr) address = d->d_un.d_ptr;
      if (address < library->l_addr) address += library->l_addr;
      strings = reinterpret_cast<const char*>(address);
    }
  std::vector<std::string> needed;
  if (strings == nullptr) return needed;
  for (const ElfW(Dyn)* d = library->l_ld; d->d_tag != DT_NULL; ++d)
    if (d->d_tag == DT_NEEDED) needed.emplace_back(strings + d->d_un.d_val);
  return needed;
}

class Collector {
 public:
  // Post-order: a library's dependencies are appended before it.
  void visit(void* handle, const std::string& what, bool isPlugin, PluginBundle& bundle) {
    link_map* map = nullptr;
    if (dlinfo(handle, RTLD_DI_LINKMAP, &map) != 0 || map == nullptr)
      throw std::runtime_error("cannot inspect the loaded library '" + what + "'");
    const std::string file = map->l_name;
    if (!seen_.insert(file).second) return;
    for (const std::string& soname : neededOf(map)) {
      if (isSystemRuntime(soname)) continue;
      // Already loaded as a dependency of the plugin: RTLD_NOLOAD finds it by soname without loading.
      void* dependency = dlopen(soname.c_str(), RTLD_LAZY | RTLD_NOLOAD);
      if (dependency == nullptr) throw std::runtime_error("'" + file + "' needs '" + soname + "', which is not loaded");
      try {
        visit(dependency, soname, false, bundle);
      } catch (...) {
        dlclose(dependency);
        throw;
      }
      dlclose(dependency);
    }
    if (!isPlugin) bundle.libraries.emplace_back(file);
  }

 private:
  std::set<std::string> seen_;
};

}  // namespace

bool isSystemRuntime(const std::string& soname) {
  // The sanitizer runtimes of a -DMECHSIM_SANITIZE build are per process like glibc: the importer
  // (built with them) has them already, and loading a second copy aborts ("shadow memory range").
  static const char* const kRuntime[] = {"libc.so", "libm.so", "libstdc++.so", "libgcc_s.so", "libpthread.so",
                                         "libdl.so", "librt.so", "libmvec.so", "ld-linux", "libasan.so", "libubsan.so"};
  for (const char* r : kRuntime)
    if (soname.rfind(r, 0) == 0) return true;
  return false;
}

PluginBundle collectBundle(const std::filesystem::path& pluginFile) {
  void* plugin = dlopen(pluginFile.c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (plugin == nullptr) throw std::runtime_error("cannot load plugin '" + pluginFile.string() + "': " + dlerror());
  PluginBundle bundle;
  bundle.plugin = pluginFile;
  try {
    Collector().visit(plugin, pluginFile.string(), true, bundle);
  } catch (...) {
    dlclose(plugin);
    throw;
  }
  dlclose(plugin);
  return bundle;
}

}  // namespace mechsim::fmi
