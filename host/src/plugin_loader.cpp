#include "mechsim/host/plugin_loader.hpp"

#include <algorithm>
#include <boost/dll/shared_library.hpp>
#include <chrono>
#include <cstdlib>
#include <set>
#include <sstream>
#include <system_error>

#include "plugin_probe.hpp"
#include "writable_by_others.hpp"

namespace mechsim::host {

namespace fs = std::filesystem;

class LoadedLibrary {
 public:
  explicit LoadedLibrary(const fs::path& file)
      : library(boost::dll::fs::path(file.string()), boost::dll::load_mode::rtld_now) {}
  boost::dll::shared_library library;
};

namespace {

constexpr const char* kEntryPoint = "mechsim_plugin";

[[noreturn]] void refuse(const fs::path& file, const std::string& reason) {
  throw PluginLoadError("plugin file '" + file.string() + "': " + reason);
}

// Checks the descriptor fields the host relies on, after the ABI check made its layout trustworthy.
void validate(const PluginDescriptor& d, const fs::path& file) {
  if (d.name == nullptr || *d.name == '\0') refuse(file, "descriptor has no plugin name");
  if (d.version == nullptr) refuse(file, std::string("plugin '") + d.name + "' has no version");
  if (d.kindCount > 0 && d.kinds == nullptr)
    refuse(file, std::string("plugin '") + d.name + "' declares " + std::to_string(d.kindCount) +
                     " kinds but no kind table");
  std::set<std::string> seen;
  for (std::uint32_t i = 0; i < d.kindCount; ++i) {
    const ComponentKind& k = d.kinds[i];
    const std::string where = std::string("plugin '") + d.name + "' kind #" + std::to_string(i);
    if (k.name == nullptr || *k.name == '\0') refuse(file, where + " has no name");
    if (k.create == nullptr) refuse(file, where + " ('" + k.name + "') has no factory");
    if (!seen.insert(k.name).second) refuse(file, where + ": kind '" + k.name + "' is listed twice");
  }
}

}  // namespace

Plugin::Plugin(std::shared_ptr<LoadedLibrary> library, const PluginDescriptor* descriptor, fs::path file)
    : library_(std::move(library)), descriptor_(descriptor), file_(std::move(file)) {}

std::shared_ptr<const Plugin> Plugin::load(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) refuse(file, "no such file");
  if (!fs::is_regular_file(file, ec)) refuse(file, "not a regular file");
  const fs::path absolute = fs::absolute(file, ec).lexically_normal();

  std::shared_ptr<LoadedLibrary> library;
  try {
    library = std::make_shared<LoadedLibrary>(absolute);
  } catch (const std::exception& e) {
    refuse(absolute, std::string("cannot be loaded as a shared library: ") + e.what());
  }
  if (!library->library.has(kEntryPoint))
    refuse(absolute, std::string("not a mechsim plugin (no '") + kEntryPoint + "' entry point)");
  const PluginDescriptor* descriptor = nullptr;
  try {
    descriptor = library->library.get_alias<PluginEntry>(kEntryPoint)();
  } catch (const std::exception& e) {
    refuse(absolute, std::string("the entry point threw: ") + e.what());
  }
  if (descriptor == nullptr) refuse(absolute, "entry point returned no descriptor");

  // abiMajor/abiMinor sit at fixed offsets in every ABI version: read them before anything else.
  const std::uint32_t major = descriptor->abiMajor;
  const std::uint32_t minor = descriptor->abiMinor;
  if (major != kAbiMajor) {
    std::ostringstream os;
    os << "plugin ABI version " << major << "." << minor << " is incompatible with this host's ABI version "
       << kAbiMajor << "." << kAbiMinor << " (the major versions differ); rebuild the plugin against this mechsim";
    refuse(absolute, os.str());
  }
  validate(*descriptor, absolute);
  return std::shared_ptr<const Plugin>(new Plugin(std::move(library), descriptor, absolute));
}

const ComponentKind* Plugin::findKind(const std::string& kind) const noexcept {
  for (std::uint32_t i = 0; i < descriptor_->kindCount; ++i)
    if (kind == descriptor_->kinds[i].name) return &descriptor_->kinds[i];
  return nullptr;
}

std::shared_ptr<Component> Plugin::createComponent(const std::string& kind) const {
  const ComponentKind* k = findKind(kind);
  if (k == nullptr) throw PluginLoadError("plugin '" + name() + "' has no component kind '" + kind + "'");
  Component* raw = k->create();
  if (raw == nullptr)
    throw PluginLoadError("plugin '" + name() + "': the factory of kind '" + kind + "' returned no instance");
  // The deleter runs the plugin's virtual destructor, then releases its hold on the library.
  return std::shared_ptr<Component>(raw, [library = library_](Component* c) { delete c; });
}

std::shared_ptr<Mechanism> Plugin::createMechanism() const {
  if (!hasMechanism()) throw PluginLoadError("plugin '" + name() + "' provides no mechanism");
  Mechanism* raw = descriptor_->createMechanism();
  if (raw == nullptr) throw PluginLoadError("plugin '" + name() + "': the mechanism factory returned no instance");
  return std::shared_ptr<Mechanism>(raw, [library = library_](Mechanism* m) { delete m; });
}

std::vector<fs::path> PluginRegistry::defaultSearchPath(const std::vector<fs::path>& extra) {
  std::vector<fs::path> path = extra;
  if (const char* env = std::getenv("MECHSIM_PLUGIN_PATH")) {
    std::stringstream folders(env);
    for (std::string folder; std::getline(folders, folder, ':');)
      if (!folder.empty()) path.emplace_back(folder);
  }
#ifdef MECHSIM_BUILD_PLUGIN_DIR
  path.emplace_back(MECHSIM_BUILD_PLUGIN_DIR);
#endif
  return path;
}

PluginRegistry::PluginRegistry(const std::vector<fs::path>& searchPath, Probe probe) : probe_(probe) {
  for (const auto& p : searchPath) addPath(p);
}

void PluginRegistry::checkPermissions(const fs::path& path, const char* what) {
  std::error_code ec;
  const fs::path key = fs::weakly_canonical(path, ec);
  if (!permissionsChecked_.insert(ec ? path : key).second) return;
  if (const std::string who = writableByOthers(path); !who.empty())
    warnings_.push_back(std::string(what) + " '" + path.string() + "' is " + who +
                        ", who could make mechsim run their code (chmod go-w it)");
}

void PluginRegistry::addPath(const fs::path& folderOrFile) {
  std::error_code ec;
  if (!fs::is_directory(folderOrFile, ec)) {
    if (fs::exists(folderOrFile, ec)) {
      // Whoever can write the folder can replace the file.
      checkPermissions(folderOrFile.parent_path().empty() ? "." : folderOrFile.parent_path(), "plugin folder");
      addFile(folderOrFile);
    } else {
      failures_.push_back({folderOrFile, "plugin folder '" + folderOrFile.string() + "' does not exist"});
    }
    return;
  }
  checkPermissions(folderOrFile, "plugin folder");
  const std::string suffix = boost::dll::shared_library::suffix().string();
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folderOrFile, ec))
    if (entry.path().extension() == suffix && !fs::is_directory(entry.path(), ec)) files.push_back(entry.path());
  if (ec) failures_.push_back({folderOrFile, "plugin folder '" + folderOrFile.string() + "': " + ec.message()});
  std::sort(files.begin(), files.end());  // a stable load order makes duplicate resolution reproducible
  for (const auto& f : files) addFile(f);
}

bool PluginRegistry::addFile(const fs::path& file) {
  // Generous for a load (tens of milliseconds), short enough that a hanging file does not look like a hung host.
  constexpr std::chrono::milliseconds kProbeTimeout{10000};
  checkPermissions(file, "plugin file");
  if (const std::string refused = probe_ == Probe::inChild ? probePluginInChild(file, kProbeTimeout) : std::string();
      !refused.empty()) {
    failures_.push_back({file, refused});
    return false;
  }
  std::shared_ptr<const Plugin> plugin;
  try {
    plugin = Plugin::load(file);
  } catch (const PluginLoadError& e) {
    failures_.push_back({file, e.what()});
    return false;
  }
  std::error_code ec;
  for (const auto& other : plugins_) {
    if (fs::equivalent(other->file(), plugin->file(), ec)) return true;  // same file found twice on the path
    const std::string skipped = "plugin file '" + plugin->file().string() + "' skipped: ";
    if (other->name() == plugin->name()) {
      failures_.push_back({file, skipped + "plugin '" + plugin->name() + "' is already loaded from '" +
                                     other->file().string() + "'"});
      return false;
    }
    for (std::uint32_t i = 0; i < plugin->descriptor().kindCount; ++i) {
      const std::string kind = plugin->descriptor().kinds[i].name;
      if (other->findKind(kind) != nullptr) {
        failures_.push_back({file, skipped + "duplicate component kind '" + kind + "' (plugin '" + plugin->name() +
                                       "'), already provided by plugin '" + other->name() + "' from '" +
                                       other->file().string() + "'"});
        return false;
      }
    }
  }
  plugins_.push_back(std::move(plugin));
  return true;
}

const Plugin* PluginRegistry::pluginForKind(const std::string& kind) const noexcept {
  for (const auto& p : plugins_)
    if (p->findKind(kind) != nullptr) return p.get();
  return nullptr;
}

const Plugin* PluginRegistry::findPlugin(const std::string& name) const noexcept {
  for (const auto& p : plugins_)
    if (p->name() == name) return p.get();
  return nullptr;
}

std::vector<std::string> PluginRegistry::kindNames() const {
  std::vector<std::string> names;
  for (const auto& p : plugins_)
    for (std::uint32_t i = 0; i < p->descriptor().kindCount; ++i) names.emplace_back(p->descriptor().kinds[i].name);
  return names;
}

std::shared_ptr<Component> PluginRegistry::createComponent(const std::string& kind) const {
  return pluginFor(kind).createComponent(kind);
}

const Plugin& PluginRegistry::pluginFor(const std::string& kind) const {
  if (const Plugin* p = pluginForKind(kind)) return *p;
  std::string known;
  for (const auto& k : kindNames()) known += (known.empty() ? "" : ", ") + k;
  std::string message = "unknown component kind '" + kind + "' (known kinds: " + (known.empty() ? "none" : known) + ")";
  if (!failures_.empty())
    message += "; " + std::to_string(failures_.size()) + " plugin file(s) failed to load, see `mechsim list`";
  throw PluginLoadError(message);
}

std::shared_ptr<Mechanism> PluginRegistry::createMechanism(const std::string& pluginName) const {
  if (const Plugin* p = findPlugin(pluginName)) return p->createMechanism();
  throw PluginLoadError("unknown plugin '" + pluginName + "'");
}

}  // namespace mechsim::host
