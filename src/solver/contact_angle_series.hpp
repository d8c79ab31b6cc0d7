#pragma once
// The contact-angle probes of a scene (Scene::contact_angle_probes) measured at every row of the
// time series: the liquid's indicator field is built from the host copy of the state and each
// probe's wall is handed to measure_contact_angle (analysis/contact_angle.hpp).
#include "neighbours/cell_grid.hpp"
#include "scene/scene.hpp"
#include "state/particle_state.hpp"

#include <string>
#include <vector>

namespace capsph {

// The time series' columns for this scene: TimeSeriesWriter::standard_columns(), then for each
// probe P: theta_P (degrees, through the liquid), contact_x_P, contact_y_P (m, where the fitted
// interface meets the wall) and fit_points_P (interface points in the fit; 0: not measurable in
// this row, and the other three are 0 too); then for each velocity-profile probe V: u_wall_V,
// u_centre_V (m/s, analysis/velocity_profile.hpp) and profile_points_V (0: no fit).
std::vector<std::string> series_columns(const Scene& scene);

class ContactAngleSeries {
 public:
  explicit ContactAngleSeries(const Scene& scene);
  // Appends the values of every probe to `row`, in the order of series_columns().
  void append(const ParticleState<Kokkos::HostSpace>& state, std::vector<double>& row) const;

 private:
  const Scene& scene_;
  CellGrid grid_;
};

}  // namespace capsph
