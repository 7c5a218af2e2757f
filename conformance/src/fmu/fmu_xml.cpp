#include "fmu_xml.hpp"

#include <zip.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace mechsim::conformance {

namespace {

struct CloseArchive {
  void operator()(zip_t* z) const noexcept { zip_discard(z); }
};

std::string attribute(const XMLElement* e, const char* name) {
  const char* value = e->Attribute(name);
  return value ? value : "";
}

}  // namespace

std::string readFmuXml(const std::string& fmu, FmuXml& xml) {
  int code = 0;
  std::unique_ptr<zip_t, CloseArchive> archive(zip_open(fmu.c_str(), ZIP_RDONLY, &code));
  if (!archive) return "'" + fmu + "' cannot be opened as a zip archive";
  zip_stat_t stat;
  zip_file_t* entry = zip_fopen(archive.get(), "modelDescription.xml", 0);
  if (entry == nullptr || zip_stat(archive.get(), "modelDescription.xml", 0, &stat) != 0) {
    if (entry) zip_fclose(entry);
    return "no modelDescription.xml at the root of the archive";
  }
  std::string text(static_cast<std::size_t>(stat.size), '\0');
  const zip_int64_t n = zip_fread(entry, text.data(), text.size());
  zip_fclose(entry);
  if (n < 0 || static_cast<zip_uint64_t>(n) != stat.size) return "modelDescription.xml cannot be read from the archive";

  xml.document = std::make_unique<tinyxml2::XMLDocument>();
  if (xml.document->Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    return "modelDescription.xml:" + std::to_string(xml.document->ErrorLineNum()) +
           ": malformed XML: " + xml.document->ErrorStr();
  xml.root = xml.document->RootElement();
  if (xml.root == nullptr || std::strcmp(xml.root->Name(), "fmiModelDescription") != 0)
    return "modelDescription.xml: the root element is not <fmiModelDescription>";
  const std::string version = attribute(xml.root, "fmiVersion");
  xml.fmiVersion = version.rfind("3.", 0) == 0 ? 3 : version == "2.0" ? 2 : 0;

  const XMLElement* list = xml.root->FirstChildElement("ModelVariables");
  std::size_t index = 0;
  for (const XMLElement* e = list ? list->FirstChildElement() : nullptr; e; e = e->NextSiblingElement()) {
    XmlVariable v;
    v.element = e;
    v.typed = xml.fmiVersion == 2 ? e->FirstChildElement() : e;
    v.type = v.typed ? v.typed->Name() : "";
    v.index = ++index;
    v.name = attribute(e, "name");
    v.causality = attribute(e, "causality");
    v.variability = attribute(e, "variability");
    v.initial = attribute(e, "initial");
    v.hasStart = v.typed != nullptr && (v.typed->Attribute("start") != nullptr ||
                                        (xml.fmiVersion == 3 && v.typed->FirstChildElement("Start") != nullptr));
    v.valueReference = unsigned32(e->Attribute("valueReference"));
    xml.variables.push_back(std::move(v));
  }
  return {};
}

std::string where(const XMLElement* e) {
  const char* name = e->Attribute("name");
  return "modelDescription.xml:" + std::to_string(e->GetLineNum()) + ": <" + e->Name() +
         (name ? std::string(" name=\"") + name + "\"" : "") + ">";
}

bool isFloatType(int fmiVersion, const std::string& type) {
  return fmiVersion == 2 ? type == "Real" : type == "Float64" || type == "Float32";
}

std::optional<std::uint32_t> unsigned32(const char* text) {
  if (text == nullptr || *text == '\0' || *text == '-' || *text == '+' || *text == ' ') return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(text, &end, 10);
  if (*end != '\0' || errno != 0 || n > 0xffffffffULL) return std::nullopt;
  return static_cast<std::uint32_t>(n);
}

std::vector<std::string> items(const char* list) {
  std::vector<std::string> out;
  std::istringstream in(list ? list : "");
  for (std::string item; in >> item;) out.push_back(item);
  return out;
}

}  // namespace mechsim::conformance
