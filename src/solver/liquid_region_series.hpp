#pragma once
// The [[liquid_region]] probes of a scene (Scene::liquid_region_probes) measured at every row of
// the time series from the host copy of the state (analysis/liquid_region.hpp).
#include "scene/scene.hpp"
#include "state/particle_state.hpp"

#include <string>
#include <vector>

namespace capsph {

// For each probe P: liquid_area_P (m^2 per unit depth), saturation_P (liquid / pore area) and,
// when the probe has a front direction, front_P (m). series_columns() appends these after the
// contact-angle columns.
std::vector<std::string> liquid_region_columns(const Scene& scene);

class LiquidRegionSeries {
 public:
  explicit LiquidRegionSeries(const Scene& scene) : scene_(scene) {}
  // Appends the values of every probe to `row`, in the order of liquid_region_columns().
  void append(const ParticleState<Kokkos::HostSpace>& state, std::vector<double>& row) const;

 private:
  const Scene& scene_;
};

}  // namespace capsph
