#pragma once
// The benchmarks' shared fixture (lattice_setup.cpp): a square lattice of spacing L0 = 1 mm with
// the Gaussian kernel (h = 1.3 L0, cut at 3h), optionally a few solid rows at the bottom, its cell
// list, the pair counts behind the pairs/s counter, the counters, the fenced manual-time loop and
// the N = 1e3 ... 1e6 registration every program uses.
#include "neighbours/cell_list.hpp"
#include "neighbours/contact_lists.hpp"
#include "smoothing/gaussian.hpp"

#include <benchmark/benchmark.h>

#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace capsph::bench {

using Exec = Kokkos::DefaultExecutionSpace;
using Space = Exec::memory_space;

// The symmetric row sweeps run on CPU threads only (a GPU runs the gather loops): on a GPU their
// benchmarks skip with this message (call before the timed loop; true: skipped).
inline bool skipped_off_cpu_threads(benchmark::State& st) {
  if (std::is_same_v<Space, Kokkos::HostSpace>) return false;
  st.SkipWithError("the symmetric row sweeps run on CPU threads only");
  return true;
}

constexpr Real lattice_spacing = 1e-3;  // L0 (m)
constexpr Real rest_density = 1000;     // kg/m^3
constexpr int wall_rows = 6;            // solid rows of the capillary lattice: one pair range

// A lattice in the cell order the solver keeps (or in creation order), with its cell list built
// by kind (fluid particles first, neighbours/cell_list.hpp).
struct Lattice {
  GaussianKernel kernel;  // h = 1.3 L0
  CellGrid grid;
  ParticleState<Space> state;
  CellList<Exec> cells;
  int n_fluid = 0;
  ContactLists<Exec> contacts;  // for the grid's cut-off
};

struct LatticeOptions {
  int solid_rows = 0;      // bottom rows made solid (material 1, motion group 0)
  Real max_cutoff = 0;     // largest cut-off of the loops run (0: the kernel support, 3.9 L0);
                           // cells as the solver makes them: half the support high, a
                           // quarter wide
  bool cell_order = true;  // false: creation (row-major) order, the list built for it
};

// side x side particles, side = round(sqrt(count)), in a bounded square box [0, side L0]^2: fluid
// (material 0) at rho0 in a smooth 1 cm/s cellular flow (so that about half the pairs approach and
// the artificial viscosity works), solids (material 1, group 0) at rest.
Lattice make_lattice(int count, const LatticeOptions& options = {});

// Ordered pairs (i, j) with r_ij below the cut-off. density_pass: every i, i = j included (the
// kernel evaluations of one density pass); force_pass: fluid i only, j != i (the pairs a force
// loop evaluates).
enum class PairPass { density_pass, force_pass };
long long count_pairs(const CellList<Exec>& cells, const ParticleState<Space>& state, Real cutoff,
                      PairPass pass);

// Counters: "particles"; the rate `rate_name` (particles/s for one pass, particle-steps/s for a
// step), "pairs/s" (left out when pairs < 0) and "bytes/particle" (the particle state, the
// force loops' partner data and the neighbour structures).
void set_counters(benchmark::State& st, std::size_t particles, long long pairs,
                  const CellList<Exec>& cells, const char* rate_name = "particles/s");

// Times `timed` alone, fenced before the clock starts and inside the timed region, so asynchronous
// kernels are counted in full; `untimed` (may be empty) restores the input before each iteration.
void run_timed(benchmark::State& st, const std::function<void()>& timed,
               const std::function<void()>& untimed = {});

// A device View holding `values` (material tables, pair strengths, motions).
template <class T>
Kokkos::View<T*, Space> device_view(const char* label, const std::vector<T>& values) {
  Kokkos::View<T*, Space> view(std::string(label), values.size());
  auto host = Kokkos::create_mirror_view(view);
  for (std::size_t k = 0; k < values.size(); ++k) host(k) = values[k];
  Kokkos::deep_copy(view, host);
  return view;
}

// N = 1e3, 1e4, 1e5, 1e6, manual time in ms: BENCHMARK(f)->Apply(lattice_sizes).
void lattice_sizes(benchmark::internal::Benchmark* b);

}  // namespace capsph::bench
