#pragma once
// Time-step limits (Morris et al. 1997; docs/method.md section 1):
//   dt <= 0.25 h / c,   dt <= 0.125 h^2 / nu,   dt <= 0.25 sqrt(h / |f|max),
// and the self-owned terms' own (scene/physics_term.hpp): the capillary limit
// dt <= 0.25 sqrt(rho h^3 / (2 pi sigma)) of the pair force and of CSF, and the interfacial
// drag's (docs/walls.md): the force -k (v_l - v_s) with the largest rate k = 2 eta* N / m_l
// decays a velocity by (1 - k dt) per leapfrog step, so dt <= 0.5 / k keeps that factor at or
// above one half.
#include "core/types.hpp"

#include <string>

namespace capsph {

struct TimeStepLimits {
  Real acoustic = 1e300;  // 0.25 h / c_max
  Real viscous = 1e300;   // 0.125 h^2 / nu_max
  Real force = 1e300;     // 0.25 sqrt(h / |a|max)
  Real term = 1e300;      // the smallest of the self-owned terms' (scene/physics_term.hpp)
  std::string term_name;  // and its name

  Real smallest() const;
  // Name of the limit that sets smallest().
  std::string binding() const;
};

struct TimeStepInputs {
  Real h = 0;
  Real max_sound_speed = 0;
  Real max_kinematic_viscosity = 0;
  Real max_acceleration = 0;
  Real term_limit = 0;  // s; 0: no self-owned term limits the step
  std::string term_limit_name;
};

TimeStepLimits time_step_limits(const TimeStepInputs& in);

}  // namespace capsph
