#include "scene/pair_force_continuum.hpp"

#include "scene/pair_force_shape.hpp"

#include <cmath>
#include <stdexcept>

namespace capsph {

namespace {

constexpr Real pi = 3.14159265358979323846;

// int_0^range r^k F(r)/s dr by the midpoint rule (the shapes have kinks, no singularities).
Real shape_moment(const PairForce& pf, int k) {
  return with_pair_force_shape(pf, [&](const auto& shape) {
    const int n = 20000;
    const Real dr = pf.range / n;
    Real sum = 0;
    for (int i = 0; i < n; ++i) {
      const Real r = (i + 0.5) * dr;
      sum += std::pow(r, k) * shape.value(r) * dr;
    }
    return sum;
  });
}

}  // namespace

void check_pair_force(const PairForce& pf) {
  if (!(pf.range > 0))
    throw std::invalid_argument("surface-tension calibration: the scene has no pair force");
}

Real continuum_surface_tension(const PairForce& pf, Real spacing, Real strength) {
  check_pair_force(pf);
  const Real n = 1 / (spacing * spacing);
  return -(n * n / 3) * strength * shape_moment(pf, 3);
}

Real continuum_virial_pressure(const PairForce& pf, Real spacing, Real strength) {
  check_pair_force(pf);
  const Real n = 1 / (spacing * spacing);
  return (pi * n * n / 2) * strength * shape_moment(pf, 2);
}

Real strongest_continuum_surface_tension(const PairForce& pf, Real spacing) {
  Real s_max = 0;
  for (Real s : pf.strength) s_max = std::fmax(s_max, std::fabs(s));
  return std::fabs(continuum_surface_tension(pf, spacing, s_max));
}

Real strength_for_surface_tension(Real sigma, const PairForce& pf, Real spacing, Real ratio) {
  const Real per_unit = continuum_surface_tension(pf, spacing, 1);
  if (!(per_unit > 0))
    throw std::invalid_argument(
        "the pair-force shape gives no positive surface tension for a positive strength");
  if (!(ratio > 0)) throw std::invalid_argument("the calibration ratio must be positive");
  return sigma / (per_unit * ratio);
}

}  // namespace capsph
