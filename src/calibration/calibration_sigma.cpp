#include "calibration/calibration_sigma.hpp"

#include "core/execution_spaces.hpp"
#include "output/profiling_region.hpp"
#include "scene/particle_builder.hpp"
#include "solver/simulation.hpp"

#include <stdexcept>
#include <string>

namespace capsph {

template <class ExecSpace>
SigmaCalibration calibrate_surface_tension(const Scene& scene,
                                           const CalibrationSettings& settings) {
  impl::ProfilingRegion region("capsph::analysis::calibrate_surface_tension");
  const PairForce* pair_force = pair_force_of(scene);
  if (!pair_force)
    throw std::invalid_argument("surface-tension calibration: the scene has no pair force");
  check_pair_force(*pair_force);
  int disc = -1;
  for (std::size_t b = 0; b < scene.blocks.size() && disc < 0; ++b)
    if (scene.blocks[b].shape == BlockShape::disc && scene.blocks[b].kind == ParticleKind::fluid)
      disc = static_cast<int>(b);
  if (disc < 0)
    throw std::invalid_argument("surface-tension calibration: the scene has no fluid disc block");
  const Block& drop = scene.blocks[static_cast<std::size_t>(disc)];

  std::vector<Real> radii = settings.radii;
  if (radii.empty())
    for (Real k : {12.0, 18.0, 24.0}) radii.push_back(k * scene.spacing);

  SigmaCalibration cal;
  const Real start = scene.relax_time + settings.settle;
  if (!(start < scene.end_time))
    throw std::invalid_argument("surface-tension calibration: the scene ends (" +
                                std::to_string(scene.end_time) + " s) before sampling starts (" +
                                std::to_string(start) + " s)");
  std::vector<Real> r_area, p_virial, p_eos;
  for (Real radius : radii) {
    Scene s = scene;
    Block& b = s.blocks[static_cast<std::size_t>(disc)];
    b.radius = radius;
    // The drop and the reach of its pair forces must stay inside the domain.
    const Real reach = radius + pair_force->range;
    if (b.center[0] - reach < s.domain.xmin || b.center[0] + reach > s.domain.xmax ||
        b.center[1] - reach < s.domain.ymin || b.center[1] + reach > s.domain.ymax)
      throw std::invalid_argument("surface-tension calibration: a drop of radius " +
                                  std::to_string(radius) + " m around block '" + drop.name +
                                  "' does not fit the domain");
    Simulation<ExecSpace> sim(s, build_particles(s));
    std::vector<DropMeasurement> samples;
    Real next = start;
    long next_step = 0;
    while (sim.time() < s.end_time) {
      sim.limit_next_step(s.end_time - sim.time());
      sim.step();
      const bool due = settings.sample_interval > 0 ? sim.time() >= next : sim.steps() >= next_step;
      if (sim.time() >= start && due) {
        samples.push_back(measure_drop(sim.host_state(), s, settings.drop));
        next = sim.time() + settings.sample_interval;
        next_step = sim.steps() + 20;
      }
    }
    if (samples.empty())
      throw std::invalid_argument("surface-tension calibration: no sample before the end time");
    LaplaceDrop d;
    d.radius = radius;
    d.measured = average(samples);
    d.samples = samples.size();
    d.steps = sim.steps();
    cal.drops.push_back(d);
    r_area.push_back(d.measured.radius_area);
    p_virial.push_back(d.measured.core_virial_pressure);
    p_eos.push_back(d.measured.core_pressure);
  }
  cal.virial_fit = fit_laplace(r_area, p_virial);
  cal.eos_fit = fit_laplace(r_area, p_eos);
  const Real s_ll =
      pair_force->strength.at(static_cast<std::size_t>(drop.material) * scene.materials.size() +
                              static_cast<std::size_t>(drop.material));
  cal.estimated_sigma = continuum_surface_tension(*pair_force, scene.spacing, s_ll);
  cal.measured_sigma = settings.use_virial_pressure ? cal.virial_fit.slope : cal.eos_fit.slope;
  cal.ratio = cal.estimated_sigma != 0 ? cal.measured_sigma / cal.estimated_sigma : 0;
  return cal;
}

#define CAPSPH_INSTANTIATE_SIGMA_CALIBRATION(Space)                        \
  template SigmaCalibration calibrate_surface_tension<Space>(const Scene&, \
                                                             const CalibrationSettings&);
CAPSPH_FOR_EACH_EXECUTION_SPACE(CAPSPH_INSTANTIATE_SIGMA_CALIBRATION)

}  // namespace capsph
