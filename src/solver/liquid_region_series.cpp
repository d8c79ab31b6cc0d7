#include "solver/liquid_region_series.hpp"

#include "analysis/liquid_region.hpp"

namespace capsph {

std::vector<std::string> liquid_region_columns(const Scene& scene) {
  std::vector<std::string> columns;
  for (const auto& p : scene.liquid_region_probes) {
    columns.push_back("liquid_area_" + p.name);
    columns.push_back("saturation_" + p.name);
    if (p.front_axis >= 0) columns.push_back("front_" + p.name);
  }
  return columns;
}

void LiquidRegionSeries::append(const ParticleState<Kokkos::HostSpace>& state,
                                std::vector<double>& row) const {
  for (const auto& p : scene_.liquid_region_probes) {
    const LiquidRegionMeasure m = measure_liquid_region(state, scene_.materials, p);
    row.push_back(m.liquid_area);
    row.push_back(m.saturation);
    if (p.front_axis >= 0) row.push_back(m.front);
  }
}

}  // namespace capsph
