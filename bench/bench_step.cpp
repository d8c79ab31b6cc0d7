// One full Simulation::step (kick, drift, cell-list build, the periodic reorder, density, EOS,
// fluid forces, max |a|, kick, time-step limits) on cases/dam_break.toml sized to N: the
// case file itself (water column 1 m x 2 m in a 4 m tank with 3 wall layers, Gaussian h = 1.3 L0,
// Tait c = 63 m/s, artificial viscosity alpha = 0.02, gravity) with the spacing L0 = 1/w m chosen
// so that its 2 w^2 fluid and 30 w + 18 wall particles make about N. The run is started once per
// size; the timed steps follow each other from t = 0, so the reorder's cost is spread over them as
// in a run. dam_break_step/mixed and /float: the same in mixed and float precision
// (discretisation.precision, core/precision.hpp). dam_break_step/morris: the configuration of
// the LAMMPS comparison (LAMMPS's sph/taitwater/morris): Morris laminar viscosity with water's
// mu = 1e-3 Pa s and no-slip walls instead of the artificial viscosity, in double.
// tube_step: one step of cases/tube_quick.toml (L0 = 50 um, the spline pair force over 6 L0,
// the tube's walls, the smooth interfacial force and Morris viscosity) with its column widened and
// heightened to about N particles at the case's own spacing, so the work per particle stays the
// case's. tube_case_step/quick and /paper: the tube case files as they are (cases/tube_quick.toml,
// 2016 particles at L0 = 50 um; cases/tube_paper.toml, 5760 at 25 um), one step as a run takes it,
// the neighbour list kept while no particle has moved half the skin; /quick_rebuilt and
// /paper_rebuilt: the same with no skin, the list rebuilt every step, so the difference is
// the cost of a rebuild (binning, reorder, partner data, contact lists) per step.
// On a GPU the sizes go on to 4e6 (docs/cuda.md).
#include "lattice_setup.hpp"
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"
#include "solver/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using namespace capsph;
using namespace capsph::bench;

std::string number(const double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

Scene dam_break_scene(const int count, const std::string& precision,
                      std::vector<std::string> physics = {}) {
  // 2 w^2 + 30 w + 18 = N: the column (w x 2w), the tank's bottom (3 (4w + 6)) and its sides
  // (2 x 3 x 3w).
  const double w = std::round((-30 + std::sqrt(900 + 8.0 * (count - 18))) / 4);
  const double spacing = 1 / w, margin = 3 * spacing;  // the case's domain: 3 L0 around the tank
  std::vector<std::string> overrides = {
      "discretisation.spacing=" + number(spacing),
      "domain.min=[" + number(-margin) + ", " + number(-margin) + "]",
      "domain.max[0]=" + number(4 + margin), "discretisation.precision=\"" + precision + "\""};
  overrides.insert(overrides.end(), physics.begin(), physics.end());
  return read_scene(std::string(CAPSPH_CASES_DIR) + "/dam_break.toml", overrides);
}

// Times Simulation::step of `scene` from t = 0.
void scene_step(benchmark::State& st, const Scene& scene) {
  Simulation<Exec> sim(scene, build_particles(scene));
  run_timed(st, [&] { sim.step(); });

  // Pair evaluations of a step: one density pass (every i, i = j included) and one force pass
  // (fluid i) within the SPH support (a tube's capillary loop, 6 L0, is not counted), counted on
  // a copy of the final state with a cell list of the solver's grid (simulation.cpp: cells half a
  // support high, a quarter wide), reordered once so that it holds the reorder scratch the
  // solver's list holds (bytes/particle).
  const Real support = smoothing_support_factor(scene.kernel) * scene.smoothing_length();
  ParticleState<Space> state;
  deep_copy_state(state, sim.state());
  CellList<Exec> cells;
  cells.build(make_cell_grid(scene.domain, support, scene.periodic_x, scene.periodic_y,
                             support / columns_per_support, support / cells_per_support),
              state);
  cells.reorder(state);
  const long long pairs = count_pairs(cells, state, support, PairPass::density_pass) +
                          count_pairs(cells, state, support, PairPass::force_pass);
  set_counters(st, state.size(), pairs, cells, "particle-steps/s");
}

void dam_break_step_in(benchmark::State& st, const std::string& precision) {
  scene_step(st, dam_break_scene(static_cast<int>(st.range(0)), precision));
}

void dam_break_step(benchmark::State& st) { dam_break_step_in(st, "double"); }

// The lattice sizes (1e3 ... 1e6) and, on a GPU, 4e6.
void step_sizes(benchmark::internal::Benchmark* b) {
  lattice_sizes(b);
  if constexpr (!std::is_same_v<Space, Kokkos::HostSpace>) b->Arg(4000000);
}

// The step sizes and the case's own, 23 018 particles (L0 = 0.01 m: the LAMMPS comparison's).
void dam_break_sizes(benchmark::internal::Benchmark* b) {
  step_sizes(b);
  b->Arg(23018);
}

void dam_break_step_morris(benchmark::State& st) {
  scene_step(
      st, dam_break_scene(static_cast<int>(st.range(0)), "double",
                          {"physics.artificial_viscosity.alpha=0", "physics.laminar_viscosity=true",
                           "material.water.viscosity=1e-3", "material.wall.viscosity=1e-3"}));
}

// The quick tube with a column of about N particles: 24 x 36 columns and rows scaled by
// sqrt(N / 864); the substrate, the walls (6 layers), their headroom above the liquid and the
// domain's margins keep the case's sizes around it.
Scene tube_scene(const int count) {
  const double spacing = 5e-5, scale = std::sqrt(count / 864.0);
  const double width = std::round(24 * scale) * spacing, height = std::round(36 * scale) * spacing;
  auto pair = [](const double a, const double b) {
    return "[" + number(a) + ", " + number(b) + "]";
  };
  return read_scene(
      std::string(CAPSPH_CASES_DIR) + "/tube_quick.toml",
      {"block.column.max=" + pair(width, height), "block.substrate.max=" + pair(width, 0),
       "wall.tube.max=" + pair(width, height + 1.2e-3),
       "domain.max=" + pair(width + 0.35e-3, height + 1.4e-3),
       "contact_angle.right.wall_point=" + pair(width, 0)});
}

void tube_step(benchmark::State& st) { scene_step(st, tube_scene(static_cast<int>(st.range(0)))); }

void tube_case_step(benchmark::State& st, const std::string& file, const bool rebuilt) {
  std::vector<std::string> overrides;
  if (rebuilt) overrides.push_back("discretisation.skin_over_spacing=0");
  const Scene scene = read_scene(std::string(CAPSPH_CASES_DIR) + "/" + file, overrides);
  scene_step(st, scene);
  st.counters["steps/s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK_CAPTURE(tube_case_step, quick, std::string("tube_quick.toml"), false)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(tube_case_step, quick_rebuilt, std::string("tube_quick.toml"), true)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(tube_case_step, paper, std::string("tube_paper.toml"), false)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(tube_case_step, paper_rebuilt, std::string("tube_paper.toml"), true)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(dam_break_step)->Apply(dam_break_sizes);
BENCHMARK(dam_break_step_morris)->Apply(dam_break_sizes);
BENCHMARK_CAPTURE(dam_break_step_in, mixed, std::string("mixed"))->Apply(dam_break_sizes);
BENCHMARK_CAPTURE(dam_break_step_in, float, std::string("float"))->Apply(dam_break_sizes);
BENCHMARK(tube_step)->Apply(step_sizes);
