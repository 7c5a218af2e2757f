#include "parameters.hpp"

#include <cmath>
#include <string>

#include "mechsim/core/error.hpp"

namespace slider_crank {

void validate(const Parameters& p) {
  for (const auto& e : parameterTable()) {
    const double value = p.*e.member;
    const bool positive = e.member != &Parameters::gravity;
    if (!std::isfinite(value) || (positive && !(value > 0.0)) || std::abs(value) > 1e6)
      throw mechsim::core::InvalidInputError(std::string("parameter '") + e.name + "' = " + std::to_string(value) +
                                             (positive ? " must be positive and at most 1e6" : " must be finite, |g| <= 1e6"));
  }
  if (!(p.rodLength > p.crankLength))
    throw mechsim::core::InvalidInputError("parameter 'rod.length' = " + std::to_string(p.rodLength) +
                                           " must exceed 'crank.length' = " + std::to_string(p.crankLength) +
                                           " so that the crank can turn");
}

}  // namespace slider_crank
