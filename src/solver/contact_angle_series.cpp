#include "solver/contact_angle_series.hpp"

#include "analysis/contact_angle.hpp"
#include "analysis/velocity_profile.hpp"
#include "output/time_series_writer.hpp"
#include "solver/liquid_region_series.hpp"

namespace capsph {

std::vector<std::string> series_columns(const Scene& scene) {
  std::vector<std::string> columns = TimeSeriesWriter::standard_columns();
  for (const auto& p : scene.contact_angle_probes)
    for (const char* prefix : {"theta_", "contact_x_", "contact_y_", "fit_points_"})
      columns.push_back(prefix + p.name);
  const std::vector<std::string> regions = liquid_region_columns(scene);
  columns.insert(columns.end(), regions.begin(), regions.end());
  for (const auto& p : scene.velocity_profile_probes)
    for (const char* prefix : {"u_wall_", "u_centre_", "profile_points_"})
      columns.push_back(prefix + p.name);
  return columns;
}

ContactAngleSeries::ContactAngleSeries(const Scene& scene) : scene_(scene) {
  const Real support = with_smoothing_kernel(scene.kernel, scene.smoothing_length(),
                                             [](auto w) { return w.support(); });
  grid_ = make_cell_grid(scene.domain, support, scene.periodic_x, scene.periodic_y);
}

void ContactAngleSeries::append(const ParticleState<Kokkos::HostSpace>& state,
                                std::vector<double>& row) const {
  if (!scene_.contact_angle_probes.empty()) {
    const LiquidField liquid(state, grid_, scene_.kernel, scene_.smoothing_length(),
                             scene_.spacing);
    for (const auto& p : scene_.contact_angle_probes) {
      const WallLine wall{p.wall_point[0], p.wall_point[1], p.wall_normal[0], p.wall_normal[1]};
      const ContactAngle a =
          measure_contact_angle(liquid, wall, p.liquid_direction, ContactLineWindow{p.near, p.far});
      if (a.valid) {
        row.insert(row.end(), {a.degrees, a.contact_x, a.contact_y, double(a.points)});
      } else {
        row.insert(row.end(), {0.0, 0.0, 0.0, 0.0});
      }
    }
  }
  for (const auto& p : scene_.velocity_profile_probes) {
    const VelocityProfile v = fit_velocity_profile(state, p);
    row.insert(row.end(), {v.valid ? v.u_wall : 0.0, v.valid ? v.u_centre : 0.0,
                           v.valid ? double(v.points) : 0.0});
  }
}

}  // namespace capsph
