// export-fmu: archive layout, modelDescription.xml against the standard's rules for every in-tree
// kind and both versions, the instantiation token, the binary's dependencies and exported symbols,
// and the command's error messages.
#include <set>
#include <sstream>

#include "fmi_test_support.hpp"
#include "mechsim/fmi/fmu_export.hpp"
#include "mechsim/fmi/function_names.hpp"
#include "mechsim/fmi/si_units.hpp"

namespace mechsim::fmi::test {
namespace {

using tinyxml2::XMLElement;

ExportOptions options(const std::string& kind, const fs::path& output, int version) {
  ExportOptions o;
  o.kind = kind;
  o.output = output;
  o.fmiVersion = version;
  o.binaryFolder = MECHSIM_FMU_BINARY_DIR;
  return o;
}

const host::PluginRegistry& plugins() {
  static const host::PluginRegistry registry(host::PluginRegistry::defaultSearchPath());
  return registry;
}

std::vector<std::string> words(const char* text) {
  std::vector<std::string> list;
  std::istringstream in(text ? text : "");
  for (std::string w; in >> w;) list.push_back(w);
  return list;
}

// An Enumeration's declaredType is an enumeration type of TypeDefinitions (3.0 <EnumerationType>, 2.0
// <SimpleType><Enumeration>) with items, and its start (if any) is the value of one of them.
void checkEnumeration(XMLElement* root, XMLElement* typed, bool fmi3, const std::string& name) {
  const char* declared = typed->Attribute("declaredType");
  ASSERT_NE(declared, nullptr) << name;
  XMLElement* types = root->FirstChildElement("TypeDefinitions");
  ASSERT_NE(types, nullptr) << name;
  for (XMLElement* t = types->FirstChildElement(fmi3 ? "EnumerationType" : "SimpleType"); t;
       t = t->NextSiblingElement(fmi3 ? "EnumerationType" : "SimpleType")) {
    if (std::string(t->Attribute("name")) != declared) continue;
    XMLElement* items = fmi3 ? t : t->FirstChildElement("Enumeration");
    ASSERT_NE(items, nullptr) << name;
    std::set<std::string> values;
    for (XMLElement* i = items->FirstChildElement("Item"); i; i = i->NextSiblingElement("Item")) {
      EXPECT_NE(i->Attribute("name"), nullptr) << name;
      values.insert(i->Attribute("value"));
    }
    EXPECT_FALSE(values.empty()) << name;
    if (const char* start = typed->Attribute("start")) {
      EXPECT_EQ(values.count(start), 1u) << name << " start " << start;
    }
    return;
  }
  ADD_FAILURE() << name << ": declaredType '" << declared << "' is not in TypeDefinitions";
}

// The rules of FMI 3.0 §2.4.7-2.4.8 / FMI 2.0 §2.2.7-2.2.8 that an exporter can get wrong.
void checkRules(const Description& d, const std::string& kind) {
  SCOPED_TRACE(kind + (d.fmi3() ? " FMI 3.0" : " FMI 2.0"));
  XMLElement* root = d.root();
  for (const char* a : {"fmiVersion", "modelName", "description", "generationTool", "generationDateAndTime"})
    EXPECT_NE(root->Attribute(a), nullptr) << a;
  EXPECT_FALSE(d.token().empty());
  XMLElement* cs = root->FirstChildElement("CoSimulation");
  ASSERT_NE(cs, nullptr);
  EXPECT_STREQ(cs->Attribute("modelIdentifier"), modelIdentifier(kind).c_str());
  EXPECT_NE(root->FirstChildElement("DefaultExperiment"), nullptr);

  std::map<std::string, BaseUnit> units;
  for (auto* u = root->FirstChildElement("UnitDefinitions")->FirstChildElement("Unit"); u; u = u->NextSiblingElement()) {
    BaseUnit b;
    XMLElement* base = u->FirstChildElement("BaseUnit");
    ASSERT_NE(base, nullptr) << u->Attribute("name");
    for (std::size_t i = 0; i < b.exponents.size(); ++i) b.exponents[i] = base->IntAttribute(kBaseUnitNames[i], 0);
    units[u->Attribute("name")] = b;
  }
  std::set<std::string> refs, names, inputs, outputs, calculatedOutputs;
  std::map<std::string, std::size_t> indexOf;
  int independents = 0;
  for (XMLElement* v : d.variables()) {
    const std::string name = v->Attribute("name"), ref = v->Attribute("valueReference");
    EXPECT_TRUE(refs.insert(ref).second) << "value reference " << ref << " used twice";
    EXPECT_TRUE(names.insert(name).second) << "name " << name << " used twice";
    indexOf[ref] = indexOf.size() + 1;
    XMLElement* typed = d.fmi3() ? v : v->FirstChildElement();
    ASSERT_NE(typed, nullptr) << name;
    const std::string type = typed->Name();
    if (type == "Float64" || type == "Real") {
      const char* unit = typed->Attribute("unit");
      ASSERT_NE(unit, nullptr) << name << " has no unit";
      EXPECT_EQ(units.count(unit), 1u) << name << ": unit '" << unit << "' is not in UnitDefinitions";
    } else {
      // Only Float variables have units and may be continuous (FMI 3.0 §2.4.7.4, FMI 2.0 §2.2.7).
      EXPECT_EQ(typed->Attribute("unit"), nullptr) << name;
      EXPECT_STRNE(v->Attribute("variability"), "continuous") << name;
      EXPECT_TRUE(std::set<std::string>({"Int64", "Integer", "Boolean", "String", "Enumeration"}).count(type)) << name;
    }
    if (type == "Enumeration") checkEnumeration(root, typed, d.fmi3(), name);
    const std::string causality = v->Attribute("causality"), initial = v->Attribute("initial") ? v->Attribute("initial") : "";
    EXPECT_NE(v->Attribute("variability"), nullptr) << name;
    if (causality == "independent") {
      ++independents;
      EXPECT_EQ(name, "time");
      EXPECT_EQ(typed->Attribute("start"), nullptr);
      continue;
    }
    EXPECT_NE(v->Attribute("description"), nullptr) << name;
    if (causality == "input") inputs.insert(ref);
    if (causality == "output") outputs.insert(ref);
    if (causality == "output" && initial == "calculated") calculatedOutputs.insert(ref);
    // start: required for inputs and exact, forbidden for calculated (both standards' tables).
    EXPECT_EQ(typed->Attribute("start") != nullptr, initial != "calculated") << name;
    if (causality == "input") {
      EXPECT_EQ(v->Attribute("initial"), nullptr) << name;
    }
    if (causality == "parameter") {
      EXPECT_EQ(initial, "exact") << name;
    }
  }
  EXPECT_EQ(independents, 1);

  // Every output listed once, in ModelStructure, depending on inputs only.
  XMLElement* structure = root->FirstChildElement("ModelStructure");
  ASSERT_NE(structure, nullptr);
  auto refOf = [&](XMLElement* e) -> std::string {
    if (d.fmi3()) return e->Attribute("valueReference");
    const std::size_t index = static_cast<std::size_t>(e->IntAttribute("index"));
    for (const auto& [r, i] : indexOf)
      if (i == index) return r;
    return "?";
  };
  std::multiset<std::string> listed;
  XMLElement* list = d.fmi3() ? structure : structure->FirstChildElement("Outputs");
  for (XMLElement* o = list ? list->FirstChildElement(d.fmi3() ? "Output" : "Unknown") : nullptr; o;
       o = o->NextSiblingElement(d.fmi3() ? "Output" : "Unknown")) {
    listed.insert(refOf(o));
    for (const auto& dep : words(o->Attribute("dependencies"))) {
      std::string depRef = dep;
      if (!d.fmi3())
        for (const auto& [r, i] : indexOf)
          if (std::to_string(i) == dep) depRef = r;
      EXPECT_EQ(inputs.count(depRef), 1u) << "output " << refOf(o) << " depends on " << dep << ", not an input";
    }
  }
  EXPECT_EQ(std::set<std::string>(listed.begin(), listed.end()), outputs);
  EXPECT_EQ(listed.size(), outputs.size()) << "an output is listed twice";
  std::set<std::string> initial;
  XMLElement* initialList = d.fmi3() ? structure : structure->FirstChildElement("InitialUnknowns");
  for (XMLElement* u = initialList ? initialList->FirstChildElement(d.fmi3() ? "InitialUnknown" : "Unknown") : nullptr;
       u; u = u->NextSiblingElement(d.fmi3() ? "InitialUnknown" : "Unknown"))
    initial.insert(refOf(u));
  EXPECT_EQ(initial, calculatedOutputs);
}

TEST(FmiExport, EveryInTreeKindGivesAValidModelDescriptionInBothVersions) {
  const fs::path dir = scratchDir();
  ASSERT_FALSE(plugins().kindNames().empty());
  for (const std::string& kind : plugins().kindNames())
    for (int version : {3, 2}) {
      const fs::path fmu = dir / (modelIdentifier(kind) + std::to_string(version) + ".fmu");
      const ExportResult r = exportFmu(plugins(), options(kind, fmu, version));
      const auto entries = readZip(fmu);
      ASSERT_EQ(entries.count("modelDescription.xml"), 1u) << kind;
      const Description d(entries.at("modelDescription.xml").data);
      EXPECT_EQ(d.token(), r.instantiationToken);
      checkRules(d, kind);
      const std::string binary = std::string("binaries/") + (version == 3 ? "x86_64-linux/" : "linux64/") +
                                 r.modelIdentifier + ".so";
      EXPECT_EQ(entries.count(binary), 1u) << kind << ": no " << binary;
      for (const auto& [name, e] : entries)
        EXPECT_TRUE(e.method == ZIP_CM_STORE || e.method == ZIP_CM_DEFLATE) << name << " method " << e.method;
    }
}

TEST(FmiExport, StartValuesAndTokenFollowTheExportedParameters) {
  const fs::path dir = scratchDir();
  auto exportWith = [&](const std::string& kind, int version, std::vector<std::string> sets) {
    ExportOptions o = options(kind, dir / "x.fmu", version);
    o.assignments = std::move(sets);
    const ExportResult r = exportFmu(plugins(), o);
    return std::make_pair(r.instantiationToken, readZip(o.output).at("modelDescription.xml").data);
  };
  const auto [token4, xml4] = exportWith("controller.pd2", 3, {"kp=4"});
  const Description d(xml4);
  EXPECT_STREQ(d.variable("kp")->Attribute("start"), "4");
  EXPECT_NE(exportWith("controller.pd2", 3, {"kp=5"}).first, token4);  // the variable table changed
  EXPECT_NE(exportWith("controller.pd2", 2, {"kp=4"}).first, token4);  // the FMI version
  EXPECT_NE(exportWith("controller.pd3", 3, {"kp=4"}).first, token4);  // the kind
  EXPECT_EQ(exportWith("controller.pd2", 3, {"kp=4"}).first, token4);  // and nothing else
}

TEST(FmiExport, SliderCrankFromOutsideTheTreeExports) {
  const fs::path dir = scratchDir();
  const auto r = runMechsim("export-fmu slider_crank.ik -o '" + (dir / "sc.fmu").string() + "' --plugin-path '" +
                            MECHSIM_SLIDER_CRANK_PLUGIN + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto entries = readZip(dir / "sc.fmu");
  checkRules(Description(entries.at("modelDescription.xml").data), "slider_crank.ik");
  EXPECT_EQ(entries.count("binaries/x86_64-linux/slider_crank_ik.so"), 1u);
}

// ldd of the FMU binary and of the bundled plugin (resolving inside the FMU first): nothing beyond
// the C/C++ runtime and the FMU's own files. Only FMI functions are exported.
TEST(FmiExport, BinaryNeedsOnlyTheRuntimeAndExportsOnlyFmiFunctions) {
  const fs::path dir = scratchDir();
  ASSERT_EQ(runMechsim("export-fmu rus6.plant -o '" + (dir / "r.fmu").string() + "'").exitCode, 0);
  unzip(dir / "r.fmu", dir / "u");
  auto allowed = [&](const std::string& line) {
    for (const char* lib : {"linux-vdso", "libc.so", "libm.so", "libstdc++.so", "libgcc_s.so", "ld-linux", "libasan",
                            "libubsan"})  // the sanitizer runtimes only in -DMECHSIM_SANITIZE builds
      if (line.find(lib) != std::string::npos) return true;
    return line.find((dir / "u").string()) != std::string::npos;
  };
  const std::string resources = (dir / "u/resources/mechsim").string();
  for (const std::string& file : {(dir / "u/binaries/x86_64-linux/rus6_plant.so").string(),
                                  resources + "/libmechsim_rus6.so"}) {
    const auto ldd = runCommand("env LD_LIBRARY_PATH='" + resources + "' ldd '" + file + "'");
    ASSERT_EQ(ldd.exitCode, 0) << ldd.output;
    std::istringstream lines(ldd.output);
    for (std::string line; std::getline(lines, line);) EXPECT_TRUE(allowed(line)) << file << ": " << line;
  }
  const auto nm = runCommand("nm -D --defined-only '" + (dir / "u/binaries/x86_64-linux/rus6_plant.so").string() + "'");
  ASSERT_EQ(nm.exitCode, 0) << nm.output;
  std::set<std::string> exported;
  std::istringstream lines(nm.output);
  for (std::string line; std::getline(lines, line);) exported.insert(line.substr(line.rfind(' ') + 1));
  const auto& list = requiredFunctions(3);  // FMI 3.0 §2.2, all interface types
  const std::set<std::string> standard(list.begin(), list.end());
  EXPECT_EQ(exported, standard);
}

TEST(FmiExport, Fmi2BinaryExportsTheCommonAndCoSimulationFunctions) {
  const auto nm = runCommand("nm -D --defined-only '" MECHSIM_FMU_BINARY_DIR "/libmechsim_fmu2.so'");
  ASSERT_EQ(nm.exitCode, 0) << nm.output;
  std::set<std::string> exported;
  std::istringstream lines(nm.output);
  for (std::string line; std::getline(lines, line);) exported.insert(line.substr(line.rfind(' ') + 1));
  const auto& list = requiredFunctions(2);
  const std::set<std::string> standard(list.begin(), list.end());
  EXPECT_EQ(exported, standard);
}

struct ErrorCase {
  std::string args;
  int exitCode;
  std::string message;
};

TEST(FmiExport, ErrorsNameWhatIsWrong) {
  const fs::path dir = scratchDir();
  const std::string out = " -o '" + (dir / "x.fmu").string() + "'";
  const std::vector<ErrorCase> cases = {
      {"no.such.kind" + out, 1, "unknown component kind 'no.such.kind'"},
      {"controller.pd2" + out + " --set nope=1", 1, "--set nope=1: kind 'controller.pd2' has no variable 'nope'"},
      {"controller.pd2" + out + " --set kp=abc", 1, "--set kp=abc: 'kp' is Float64, but 'abc' is not a finite number"},
      {"controller.pd2" + out + " --set a_cmd[1]=1", 1, "'a_cmd[1]' is an output"},
      {"trajectory.quintic" + out + " --set duration=-1", 1, "parameter 'duration' must be > 0 s, got -1"},
      {"controller.pd2" + out + " --parameter-set thesis", 1, "has no 'parameter_set' parameter"},
      {"rus6.plant" + out + " --parameter-set nope", 1, "unknown parameter set (sets: default, thesis)"},
      {"controller.pd2 -o /nonexistent-folder/x.fmu", 1, "cannot write FMU '/nonexistent-folder/x.fmu'"},
      {"controller.pd2" + out + " --fmi-version 4", 2, "--fmi-version 4: must be 3 or 2"},
      {"controller.pd2", 2, "missing -o FILE.fmu"},
  };
  for (const auto& c : cases) {
    const auto r = runMechsim("export-fmu " + c.args);
    EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "x.fmu"));
}

TEST(FmiExport, UnitsReduceToSiBaseExponents) {
  // kg, m, s, A, K, mol, cd, rad
  EXPECT_EQ(baseUnitOf("N.m"), (BaseUnit{{1, 2, -2, 0, 0, 0, 0, 0}}));
  EXPECT_EQ(baseUnitOf("rad/s2"), (BaseUnit{{0, 0, -2, 0, 0, 0, 0, 1}}));
  EXPECT_EQ(baseUnitOf("1/s"), (BaseUnit{{0, 0, -1, 0, 0, 0, 0, 0}}));
  EXPECT_EQ(baseUnitOf("kg.m2"), (BaseUnit{{1, 2, 0, 0, 0, 0, 0, 0}}));
  EXPECT_EQ(baseUnitOf("N.m.s/rad"), (BaseUnit{{1, 2, -1, 0, 0, 0, 0, -1}}));
  EXPECT_EQ(baseUnitOf("1"), BaseUnit{});
  EXPECT_THROW(baseUnitOf("furlong/s"), std::invalid_argument);
  EXPECT_THROW(baseUnitOf("m/s/s"), std::invalid_argument);
}

TEST(FmiExport, ModelIdentifierIsACIdentifier) {
  EXPECT_EQ(modelIdentifier("rus6.plant"), "rus6_plant");
  EXPECT_EQ(modelIdentifier("controller.pd12"), "controller_pd12");
  EXPECT_EQ(modelIdentifier("6dof.x-y"), "_6dof_x_y");
}

}  // namespace
}  // namespace mechsim::fmi::test
