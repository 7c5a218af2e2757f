#pragma once
// Parameters of the slider-crank (SI units) and a table that names them, so the mechanism and every
// component expose the same names without repeating them.
#include <array>

namespace slider_crank {

struct Parameters {
  double crankLength = 0.1;  // a (m): pivot O to crank pin A
  double rodLength = 0.3;    // b (m): crank pin A to slider pin B; b > a so the crank turns fully
  double crankMass = 0.5;    // m1 (kg), uniform slender crank
  double rodMass = 1.0;      // m2 (kg), uniform slender rod
  double sliderMass = 2.0;   // m3 (kg)
  double gravity = 9.81;     // g (m/s2) along −z
};

struct ParameterEntry {
  const char* name;  // e.g. "crank.length"
  const char* unit;
  const char* description;
  double Parameters::*member;
  bool geometry;  // needed for kinematics (the IK component exposes only these)
};

inline const std::array<ParameterEntry, 6>& parameterTable() {
  static const std::array<ParameterEntry, 6> table = {{
      {"crank.length", "m", "crank length a (pivot to crank pin)", &Parameters::crankLength, true},
      {"rod.length", "m", "rod length b (crank pin to slider pin), > a", &Parameters::rodLength, true},
      {"crank.mass", "kg", "crank mass (uniform slender bar)", &Parameters::crankMass, false},
      {"rod.mass", "kg", "rod mass (uniform slender bar)", &Parameters::rodMass, false},
      {"slider.mass", "kg", "slider mass", &Parameters::sliderMass, false},
      {"gravity", "m/s2", "gravitational acceleration along -z", &Parameters::gravity, false},
  }};
  return table;
}

// Throws mechsim::core::InvalidInputError naming the first parameter out of range.
void validate(const Parameters& p);

}  // namespace slider_crank
