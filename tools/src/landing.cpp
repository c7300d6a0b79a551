#include "inundate/tools/landing.hpp"

#include <algorithm>
#include <cmath>

namespace inundate::tools {

LandingStep landing_time_step(double remaining, double stable) {
  LandingStep s;
  // The number of stable steps that cover what is left (a hair of rounding does not add one).
  const double steps_left = std::max(1.0, std::ceil(remaining / stable * (1.0 - 1e-12)));
  s.last = steps_left <= 1.0;
  s.landing = steps_left <= kLandingSteps;
  s.dt = s.last ? remaining : (s.landing ? remaining / steps_left : stable);
  return s;
}

}  // namespace inundate::tools
