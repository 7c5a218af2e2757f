#include "mechsim/fmi/import/imported_fmu.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "fmu_components.hpp"
#include "mechsim/fmi/import/fmu_unzip.hpp"

namespace mechsim::fmi {

namespace fs = std::filesystem;

namespace {

struct Unzipped {
  TemporaryFolder folder;
  FmuDescription description;
  std::string binary;  // relative to the folder
};

Unzipped unzip(const fs::path& fmu) {
  TemporaryFolder folder;
  unzipFmu(fmu, folder.path());
  std::ifstream in(folder.path() / "modelDescription.xml", std::ios::binary);
  std::ostringstream xml;
  xml << in.rdbuf();
  FmuDescription d = parseModelDescription(xml.str(), "FMU '" + fmu.string() + "': modelDescription.xml");
  std::string binary = std::string("binaries/") + platformFolder(d.fmiVersion) + "/" + d.modelIdentifier + ".so";
  return {std::move(folder), std::move(d), std::move(binary)};
}

std::vector<std::string> platforms(const fs::path& folder) {
  std::vector<std::string> list;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder / "binaries", ec))
    if (entry.is_directory(ec)) list.push_back(entry.path().filename().string());
  std::sort(list.begin(), list.end());
  return list;
}

}  // namespace

ImportedFmu importFmu(const fs::path& fmu, const std::string& instanceName, const FmuLog& log,
                      const ImportOptions& options) {
  Unzipped u = unzip(fmu);
  const std::string self = "FMU '" + fmu.string() + "'";
  std::error_code ec;
  if (!fs::is_regular_file(u.folder.path() / u.binary, ec)) {
    std::string found;
    for (const auto& p : platforms(u.folder.path())) found += (found.empty() ? "" : ", ") + p;
    throw FmuError(self + ": no binary for this platform (x86_64 Linux): " + u.binary + " is missing (binaries/ holds: " +
                   (found.empty() ? "nothing" : found) + ")");
  }
  SharedObject binary((u.folder.path() / u.binary).string(), self + ": binary " + u.binary);
  FmuComponent::Context context{fmu.string(), instanceName, log, options.guardCalls};
  ImportedFmu result;
  result.description = u.description;
  if (!options.instantiationToken.empty()) u.description.instantiationToken = options.instantiationToken;
  result.component = u.description.fmiVersion == 3
                         ? makeFmu3Component(std::move(context), std::move(u.description), std::move(u.folder), std::move(binary))
                         : makeFmu2Component(std::move(context), std::move(u.description), std::move(u.folder), std::move(binary));
  if (log && !result.description.ignored.empty()) {
    std::string list;
    for (const auto& v : result.description.ignored) list += (list.empty() ? "" : ", ") + v.name + " (" + v.type + ")";
    const std::string message = std::to_string(result.description.ignored.size()) +
                                " variable(s) of a type or kind the host cannot exchange are ignored: " + list;
    log({instanceName, Status::warning, "mechsim", message});
  }
  return result;
}

FmuInspection inspectFmu(const fs::path& fmu) {
  Unzipped u = unzip(fmu);
  FmuInspection i;
  std::error_code ec;
  i.hasBinary = fs::is_regular_file(u.folder.path() / u.binary, ec);
  i.platforms = platforms(u.folder.path());
  i.binary = std::move(u.binary);
  i.description = std::move(u.description);
  return i;
}

}  // namespace mechsim::fmi
