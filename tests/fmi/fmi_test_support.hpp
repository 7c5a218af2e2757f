#pragma once
// Helpers for the FMI tests: a scratch folder, shell commands, unzipping an FMU (libzip) and reading
// its modelDescription.xml (tinyxml2).
#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <zip.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "mechsim/test/scratch_dir.hpp"
#include "mechsim/test/shell_command.hpp"

namespace mechsim::fmi::test {

namespace fs = std::filesystem;

// A fresh folder per test, named after it.
inline fs::path scratchDir() { return mechsim::test::scratchDir("mechsim_fmi_tests"); }

using mechsim::test::CommandResult;
using mechsim::test::runCommand;

inline CommandResult runMechsim(const std::string& args) {
  return runCommand("'" + std::string(MECHSIM_BINARY) + "' " + args);
}

// Every entry of `fmu`, name -> (contents, compression method).
struct ZipEntry {
  std::string data;
  int method;
};
inline std::map<std::string, ZipEntry> readZip(const fs::path& fmu) {
  std::map<std::string, ZipEntry> entries;
  int code = 0;
  zip_t* z = zip_open(fmu.c_str(), ZIP_RDONLY, &code);
  if (z == nullptr) ADD_FAILURE() << "cannot open " << fmu << " as zip (code " << code << ")";
  if (z == nullptr) return entries;
  for (zip_int64_t i = 0; i < zip_get_num_entries(z, 0); ++i) {
    zip_stat_t st;
    zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st);
    std::string data(st.size, '\0');
    zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
    if (f && st.size > 0) zip_fread(f, data.data(), st.size);
    if (f) zip_fclose(f);
    entries[st.name] = {data, st.comp_method};
  }
  zip_close(z);
  return entries;
}

// Unzips `fmu` into `folder` (created).
inline void unzip(const fs::path& fmu, const fs::path& folder) {
  for (const auto& [name, entry] : readZip(fmu)) {
    const fs::path file = folder / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << entry.data;
  }
}

// modelDescription.xml parsed, with lookups by variable name.
class Description {
 public:
  explicit Description(const std::string& xml) {
    EXPECT_EQ(doc_.Parse(xml.c_str()), tinyxml2::XML_SUCCESS) << doc_.ErrorStr();
    root_ = doc_.RootElement();
    EXPECT_NE(root_, nullptr);
  }
  tinyxml2::XMLElement* root() const { return root_; }
  bool fmi3() const { return std::string(root_->Attribute("fmiVersion")) == "3.0"; }
  std::string token() const { return root_->Attribute(fmi3() ? "instantiationToken" : "guid"); }
  // The variable elements (Float64 or ScalarVariable), in order.
  std::vector<tinyxml2::XMLElement*> variables() const {
    std::vector<tinyxml2::XMLElement*> list;
    for (auto* v = root_->FirstChildElement("ModelVariables")->FirstChildElement(); v; v = v->NextSiblingElement())
      list.push_back(v);
    return list;
  }
  tinyxml2::XMLElement* variable(const std::string& name) const {
    for (auto* v : variables())
      if (name == v->Attribute("name")) return v;
    ADD_FAILURE() << "no variable '" << name << "'";
    return nullptr;
  }
  std::string vr(const std::string& name) const {
    auto* v = variable(name);
    return v ? v->Attribute("valueReference") : "?";
  }

 private:
  tinyxml2::XMLDocument doc_;
  tinyxml2::XMLElement* root_ = nullptr;
};

}  // namespace mechsim::fmi::test
