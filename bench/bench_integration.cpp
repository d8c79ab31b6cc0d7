// Leapfrog passes (kernels/integration/leapfrog.hpp): one kick (fluid v += dt/2 a) and one drift
// (fluid x += dt v; solids moved by their prescribed motion), each alone, on the lattice with 6
// solid rows moving as motion group 0 (so the drift's solid branch evaluates a motion profile).
// A step runs kick, drift, [forces], kick.
#include "kernel_launch.hpp"
#include "lattice_setup.hpp"

namespace {

using namespace capsph;
using namespace capsph::bench;

template <class Pass>
void run_leapfrog(benchmark::State& st, Pass pass) {
  LatticeOptions options;
  options.solid_rows = wall_rows;
  Lattice lat = make_lattice(static_cast<int>(st.range(0)), options);
  // Group 0 slides along x at 1 mm/s from t = 0 on.
  const PrescribedMotion slide{Real(1e-3), 0, 0, Real(1e300), 0};
  const auto motions = device_view("capsph::bench::motions", std::vector<PrescribedMotion>{slide});
  const auto lf = leapfrog(lat.state, motions, Real(1e-6), 0);
  run_timed(st, [&] { pass(lf, lat.state.size()); });
  set_counters(st, lat.state.size(), -1, lat.cells);
}

void leapfrog_kick(benchmark::State& st) { run_leapfrog(st, kick_pass); }
void leapfrog_drift(benchmark::State& st) { run_leapfrog(st, drift_pass); }

}  // namespace

BENCHMARK(leapfrog_kick)->Apply(lattice_sizes);
BENCHMARK(leapfrog_drift)->Apply(lattice_sizes);
