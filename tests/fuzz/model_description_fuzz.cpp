// Fuzz target: modelDescription.xml text through the FMU description reader. Every input either
// parses or is refused with an FmuError; any other exception, a crash or a sanitizer report is a
// defect.
#include <cstddef>
#include <cstdint>
#include <string>

#include "mechsim/fmi/import/fmu_description.hpp"
#include "mechsim/fmi/import/fmu_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    mechsim::fmi::parseModelDescription(xml, "fuzz.fmu: modelDescription.xml");
  } catch (const mechsim::fmi::FmuError&) {
  }
  return 0;
}
