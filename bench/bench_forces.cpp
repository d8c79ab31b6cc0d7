// Force passes, one physics term at a time, on a state in cell order with its cell list built by
// kind:
//
// - the momentum pair sums of the fluid pairs (kernels/forces/momentum_pairs.hpp) with the
//   pressure gradient alone, with Monaghan artificial viscosity (alpha = 0.02, the dam break's)
//   and with artificial plus Morris laminar viscosity, on the all-fluid lattice (the solver's
//   cells: half a support high, a quarter wide), by the gather (the GPU's) and the symmetric
//   sweep (the CPU threads'); density and EOS come from one untimed pass of the scene's stages;
// - the capillary terms' stages (scene/pair_force_term.cpp, scene/repulsive_wall_term.cpp,
//   scene/interfacial_term.cpp): the spline pair force, the Monaghan-Kajtar wall and the
//   interfacial viscous force alone, and the three as a tube scene runs them, with
//   cases/tube_quick.toml's parameters in units of L0 (pair range 6 L0, wall range 2h = 2.6 L0,
//   interfacial cut-off 2 L0), on a lattice whose bottom 6 rows (one pair-force range) are solid,
//   with the grid the solver would make for the enabled terms (interaction_cutoff,
//   solver/force_stages.hpp: 6 L0 with the pair force, else 3.9 L0).
#include "kernel_launch.hpp"
#include "lattice_setup.hpp"
#include "forces/momentum_pairs.hpp"
#include "scene/physics_term.hpp"
#include "scene/scene_reader.hpp"
#include "solver/force_stages.hpp"

namespace {

using namespace capsph;
using namespace capsph::bench;

// Materials 0 (liquid) and 1 (wall): water-like, c = 63 m/s, mu = 1e-3 Pa s for the Morris term.
Kokkos::View<MaterialParams*, Space> make_materials() {
  const MaterialParams water = make_material_params(rest_density, 63, 7, 0, 1e-3);
  return device_view("capsph::bench::materials", std::vector<MaterialParams>{water, water});
}

// The fluid's physics as a scene gives it to the fluid stages: the Gaussian kernel with
// h = 1.3 L0, gravity, and the viscosity of the pass.
Scene fluid_scene(const bool artificial, const bool laminar) {
  Scene scene;
  scene.kernel = SmoothingKernelKind::gaussian;
  scene.spacing = lattice_spacing;
  scene.h_over_spacing = Real(1.3);
  scene.artificial_alpha = artificial ? Real(0.02) : 0;
  scene.laminar_viscosity = laminar;
  scene.gravity = {0, Real(-9.81)};
  return scene;
}

template <class Viscosity, class S = Real, bool symmetric = false>
void run_fluid_forces(benchmark::State& st, const Scene& scene, const Viscosity& viscosity) {
  Lattice lat = make_lattice(static_cast<int>(st.range(0)));
  const auto materials = make_materials();
  const auto partners = make_partner_data<Exec>(materials, lat.state);
  const auto ctx = stage_context(lat, materials, partners);
  for (const auto& stage : make_fluid_stages<Exec>(scene)) stage->run(ctx);  // rho and p
  auto& s = lat.state;
  Kokkos::View<Real*, Space> p_term("capsph::bench::p_over_rho2", s.size());
  const MomentumPairs<GaussianKernel, Viscosity, Space, S> pairs{
      {s.ax, s.ay}, lat.kernel, viscosity, partners, s.x, s.y, s.vx, s.vy, s.rho, p_term, s.mass};
  run_timed(st, [&] {
    Kokkos::parallel_for("capsph::pressure_term", Kokkos::RangePolicy<Exec>(0, s.size()),
                         PressureTerm<Space>{s.p, s.rho, p_term});
    Kokkos::parallel_for("capsph::body_force", Kokkos::RangePolicy<Exec>(0, s.size()),
                         BodyForce<Space>{s.ax, s.ay, s.kind, scene.gravity[0], scene.gravity[1]});
    if constexpr (symmetric)
      sweep_pairs<Exec>("capsph::fluid_forces", pairs, ctx.fluid);
    else
      gather_pairs<Exec>("capsph::fluid_forces", pairs, ctx.fluid, 0, ctx.n_fluid, true);
  });
  set_counters(st, lat.state.size(),
               count_pairs(lat.cells, lat.state, lat.kernel.support(), PairPass::force_pass),
               lat.cells);
}

const ArtificialViscosity dam_break_viscosity{Real(0.02), 0, Real(1.3) * lattice_spacing};

void fluid_forces_pressure(benchmark::State& st) {
  run_fluid_forces(st, fluid_scene(false, false), NoViscosity{});
}
void fluid_forces_artificial(benchmark::State& st) {
  run_fluid_forces(st, fluid_scene(true, false), dam_break_viscosity);
}
// The same pass with float pair sums (mixed precision).
void fluid_forces_artificial_float(benchmark::State& st) {
  run_fluid_forces<ArtificialViscosity, float>(st, fluid_scene(true, false), dam_break_viscosity);
}
// The symmetric row sweep of the same pass (the solver's loop on CPU threads).
void fluid_forces_artificial_symmetric(benchmark::State& st) {
  if (skipped_off_cpu_threads(st)) return;
  run_fluid_forces<ArtificialViscosity, Real, true>(st, fluid_scene(true, false),
                                                    dam_break_viscosity);
}
void fluid_forces_artificial_laminar(benchmark::State& st) {
  run_fluid_forces(
      st, fluid_scene(true, true),
      ArtificialAnd<LaminarViscosity>{dam_break_viscosity, {Real(1.3) * lattice_spacing}});
}

struct CapillaryTerms {
  bool pair, wall, interfacial;
};

// The capillary terms read from a scene with the lattice's spacing and h, as a run reads them:
// the spline pair force of range 6 L0 with tube_quick's strengths (N/m: liquid-liquid 3.72e-2,
// liquid-wall 2.655e-2, wall-wall 0; materials 0 and 1 as the lattice has them); K = 3 m^2/s^2,
// beta = 1, h_w = h; eta* = 0.002 Pa s, L0^S = 2 L0, per pair.
Scene capillary_terms_scene(const CapillaryTerms terms, const Precision precision) {
  const std::string text = R"([domain]
min = [0, 0]
max = [1, 1]
[discretisation]
spacing = 1e-3
h_over_spacing = 1.3
precision = ")" + std::string(precision == Precision::double_ ? "double" : "mixed") +
                           R"("
[time]
end = 1
[[material]]
name = "water"
density = 1000
sound_speed = 10
[[material]]
name = "wall"
density = 1000
sound_speed = 10
[[block]]
name = "water"
material = "water"
min = [0, 0]
max = [0.5, 0.5]
)";
  std::string tables;
  if (terms.pair)
    tables +=
        "[pair_force]\nshape = \"spline\"\nrange = 6e-3\n"
        "[[pair_force.strength]]\na = \"water\"\nb = \"water\"\ns = 3.72e-2\n"
        "[[pair_force.strength]]\na = \"water\"\nb = \"wall\"\ns = 2.655e-2\n";
  if (terms.wall) tables += "[repulsive_wall]\nstrength = 3.0\n";
  if (terms.interfacial) tables += "[interfacial_viscosity]\neta = 0.002\ncutoff = 2e-3\n";
  return parse_scene(text + tables, "bench_capillary_terms.toml");
}

void run_capillary(benchmark::State& st, const CapillaryTerms terms,
                   const Precision precision = Precision::double_) {
  const Scene scene = capillary_terms_scene(terms, precision);
  LatticeOptions options;
  options.solid_rows = wall_rows;
  options.max_cutoff = interaction_cutoff(scene);
  Lattice lat = make_lattice(static_cast<int>(st.range(0)), options);
  const auto materials = make_materials();
  const auto ctx = stage_context(lat, materials, make_partner_data<Exec>(materials, lat.state));
  // The scene's stages after the fluid's: the capillary ones.
  ForceStages<Exec> stages;
  for (const auto& term : scene.terms) term->append_stages(stages, scene);
  run_timed(st, [&] {
    for (const auto& stage : stages) stage->run(ctx);
  });
  set_counters(st, lat.state.size(),
               count_pairs(lat.cells, lat.state, terms_cutoff(scene), PairPass::force_pass),
               lat.cells);
}

void pair_force_spline(benchmark::State& st) { run_capillary(st, {true, false, false}); }
void repulsive_wall(benchmark::State& st) { run_capillary(st, {false, true, false}); }
void interfacial_viscosity(benchmark::State& st) { run_capillary(st, {false, false, true}); }
void capillary_all(benchmark::State& st) { run_capillary(st, {true, true, true}); }
void capillary_all_float(benchmark::State& st) {
  run_capillary(st, {true, true, true}, Precision::mixed);
}

}  // namespace

BENCHMARK(fluid_forces_pressure)->Apply(lattice_sizes);
BENCHMARK(fluid_forces_artificial)->Apply(lattice_sizes);
BENCHMARK(fluid_forces_artificial_float)->Apply(lattice_sizes);
BENCHMARK(fluid_forces_artificial_symmetric)->Apply(lattice_sizes);
BENCHMARK(fluid_forces_artificial_laminar)->Apply(lattice_sizes);
BENCHMARK(pair_force_spline)->Apply(lattice_sizes);
BENCHMARK(repulsive_wall)->Apply(lattice_sizes);
BENCHMARK(interfacial_viscosity)->Apply(lattice_sizes);
BENCHMARK(capillary_all)->Apply(lattice_sizes);
BENCHMARK(capillary_all_float)->Apply(lattice_sizes);
