#pragma once
// Recognises SI unit strings as mechsim writes them (FMI style): "1" for none, products with '.',
// quotients with '/', integer exponents written after the symbol ("m/s2", "kg.m2", "s-1", "m^2").
#include <string>

namespace mechsim::conformance {

// True if `unit` is a known SI unit; otherwise `why` says which part is not.
bool isSiUnit(const std::string& unit, std::string& why);

}  // namespace mechsim::conformance
