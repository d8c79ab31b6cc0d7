#include "analysis/liquid_region.hpp"

#include <cmath>

namespace capsph {

namespace {

// The share of [c - a/2, c + a/2] inside [lo, hi].
Real overlap(Real c, Real a, Real lo, Real hi) {
  const Real inside = std::fmin(c + a / 2, hi) - std::fmax(c - a / 2, lo);
  return inside > 0 ? inside / a : 0;
}

}  // namespace

LiquidRegionMeasure measure_liquid_region(const ParticleState<Kokkos::HostSpace>& s,
                                          const std::vector<Material>& materials,
                                          const LiquidRegionProbe& region) {
  LiquidRegionMeasure m;
  const Real x0 = region.min[0], y0 = region.min[1], x1 = region.max[0], y1 = region.max[1];
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Real area = s.mass(i) / materials[static_cast<std::size_t>(s.material(i))].density;
    const Real side = std::sqrt(area);
    const Real share = overlap(s.x(i), side, x0, x1) * overlap(s.y(i), side, y0, y1);
    if (share == 0) continue;
    (s.kind(i) == static_cast<int>(ParticleKind::fluid) ? m.liquid_area : m.solid_area) +=
        area * share;
  }
  m.pore_area = std::fmax(0, (x1 - x0) * (y1 - y0) - m.solid_area);
  m.saturation = m.pore_area > 0 ? m.liquid_area / m.pore_area : 0;
  if (region.front_axis >= 0 && m.pore_area > 0) {
    const std::size_t k = static_cast<std::size_t>(region.front_axis);
    const Real width = m.pore_area / (region.max[k] - region.min[k]);
    m.front = region.front_sign > 0 ? region.min[k] + m.liquid_area / width
                                    : region.max[k] - m.liquid_area / width;
  }
  return m;
}

}  // namespace capsph
