#include "core/time_step.hpp"

#include <cmath>

namespace capsph {

Real TimeStepLimits::smallest() const {
  return std::fmin(std::fmin(std::fmin(acoustic, viscous), force), term);
}

std::string TimeStepLimits::binding() const {
  const Real s = smallest();
  if (s == acoustic) return "acoustic (0.25 h/c)";
  if (s == viscous) return "viscous (0.125 h^2/nu)";
  if (s == force) return "force (0.25 sqrt(h/|f|max))";
  return term_name;
}

TimeStepLimits time_step_limits(const TimeStepInputs& in) {
  TimeStepLimits lim;
  const Real h = in.h;
  if (in.max_sound_speed > 0) lim.acoustic = 0.25 * h / in.max_sound_speed;
  if (in.max_kinematic_viscosity > 0) lim.viscous = 0.125 * h * h / in.max_kinematic_viscosity;
  if (in.max_acceleration > 0) lim.force = 0.25 * std::sqrt(h / in.max_acceleration);
  if (in.term_limit > 0) {
    lim.term = in.term_limit;
    lim.term_name = in.term_limit_name;
  }
  return lim;
}

}  // namespace capsph
