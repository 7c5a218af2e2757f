// fmu.archive: the FMU's zip archive as FMI 3.0 §2.5 / FMI 2.0 §2.3 describe it. Both allow only the
// compression methods store and deflate, no encryption, and put modelDescription.xml at the root and
// the binary at binaries/<platform>/<modelIdentifier><extension>; the platform is the tuple
// x86_64-linux in FMI 3.0 and linux64 in FMI 2.0.
#include <zip.h>

#include <set>

#include "fmu_xml.hpp"
#include "mechsim/fmi/import/fmu_error.hpp"
#include "mechsim/fmi/import/fmu_unzip.hpp"
#include "mechsim/conformance/fmu_checks.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

const char* methodName(zip_uint16_t method) {
  switch (method) {
    case ZIP_CM_BZIP2: return "bzip2";
    case ZIP_CM_LZMA: return "lzma";
    case ZIP_CM_XZ: return "xz";
    case ZIP_CM_DEFLATE64: return "deflate64";
    default: return "another method";
  }
}

// Relative, inside the archive's root, with '/' as separator (the zip format's).
bool safeName(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.find('\\') != std::string::npos) return false;
  return name != ".." && name.rfind("../", 0) != 0 && name.find("/../") == std::string::npos &&
         (name.size() < 3 || name.compare(name.size() - 3, 3, "/..") != 0);
}

}  // namespace

Finding checkFmuArchive(const std::string& fmu) {
  fmi::ZipArchive archive;
  try {
    archive = fmi::openFmuArchive(fmu);
  } catch (const fmi::FmuError& e) {
    return failed(e.what());
  }
  std::vector<std::string> problems;
  std::set<std::string> names;
  const zip_int64_t count = zip_get_num_entries(archive.get(), 0);
  for (zip_uint64_t i = 0; i < static_cast<zip_uint64_t>(count); ++i) {
    zip_stat_t st;
    if (zip_stat_index(archive.get(), i, 0, &st) != 0) {
      problems.push_back("entry " + std::to_string(i) + " cannot be read: " + zip_strerror(archive.get()));
      continue;
    }
    const std::string name = st.name ? st.name : "";
    names.insert(name);
    if (!safeName(name)) problems.push_back("entry '" + name + "' is not a relative path inside the archive");
    if ((st.valid & ZIP_STAT_COMP_METHOD) && st.comp_method != ZIP_CM_STORE && st.comp_method != ZIP_CM_DEFLATE)
      problems.push_back("entry '" + name + "' is compressed with " + methodName(st.comp_method) + " (method " +
                         std::to_string(st.comp_method) + "); the standard allows only store and deflate");
    if ((st.valid & ZIP_STAT_ENCRYPTION_METHOD) && st.encryption_method != ZIP_EM_NONE)
      problems.push_back("entry '" + name + "' is encrypted; the standard allows no encryption");
  }
  if (names.count("modelDescription.xml") == 0)
    return failed("no modelDescription.xml at the root of the archive" +
                  (problems.empty() ? std::string() : "; " + joinProblems(problems)));

  FmuXml xml;
  std::string binary = "(unknown: modelDescription.xml is not readable)";
  if (readFmuXml(fmu, xml).empty() && xml.fmiVersion != 0) {
    const XMLElement* cs = xml.root->FirstChildElement("CoSimulation");
    const char* id = cs ? cs->Attribute("modelIdentifier") : nullptr;
    if (id != nullptr) {
      const std::string platform = xml.fmiVersion == 3 ? "x86_64-linux" : "linux64";
      const std::string other = xml.fmiVersion == 3 ? "linux64" : "x86_64-linux";
      binary = "binaries/" + platform + "/" + id + ".so";
      if (names.count(binary) == 0) {
        const std::string misplaced = "binaries/" + other + "/" + id + ".so";
        problems.push_back("no " + binary + " (FMI " + (xml.fmiVersion == 3 ? "3.0" : "2.0") + "'s folder for x86_64 Linux)" +
                           (names.count(misplaced) ? "; the binary is at " + misplaced + ", the folder of FMI " +
                                                         (xml.fmiVersion == 3 ? "2.0" : "3.0")
                                                   : std::string()));
      }
    }
  }
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed(std::to_string(count) + " entries, stored or deflated; modelDescription.xml and " + binary);
}

}  // namespace mechsim::conformance
