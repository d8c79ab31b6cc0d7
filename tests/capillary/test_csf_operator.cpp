// The CSF operator (kernels/forces/csf_pairs.hpp and the stage of scene/csf_term.cpp, docs/csf.md)
// on lattices at rest, one force evaluation, no time stepping:
//  - a lattice disc of radius R = 20 L0: the smoothed colour of a disc has circles about its
//    centre as level sets, so every particle with a normal should see nhat = -r/|r| and the
//    curvature 1/r of its own circle, r its distance from the centre, and the stage's force
//    the curvature 1/R of the edge (read back from the acceleration, a = 2 sigma kappa_s n/rho0);
//  - a periodic slab: the colour gradient summed across a surface, sum_i V_i n_i / L0 per column,
//    is the smoothed colour's drop from the bulk to the edge, 1/2 (the premise of the factor 2
//    in the force);
//  - the term's stage (the symmetric sweep on the host backends) matches the same passes run
//    as gathers.
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"
#include "support/backends.hpp"
#include "forces/csf_pairs.hpp"
#include "smoothing/gaussian.hpp"
#include "scene/physics_term.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace capsph;

constexpr double spacing = 2.5e-5, sigma = 0.073;

// A liquid at L0 = 25 um with the CSF term: the [domain] keys and the [[block]] table given.
Scene csf_scene(const std::string& domain, const std::string& block, const std::string& file) {
  return parse_scene("[domain]\n" + domain +
                         "[discretisation]\nspacing = 2.5e-5\nh_over_spacing = 1.3\n"
                         "[time]\nend = 1e-3\n"
                         "[[material]]\nname = \"liquid\"\ndensity = 1000.0\nsound_speed = 10.0\n" +
                         block + "[csf]\nsurface_tension = 0.073\n",
                     file);
}

// One CSF evaluation of `scene`'s particles (in the cell list's order): the passes run as gathers
// here, with their cache, and the term's own stage (through the scene's terms) for its
// acceleration.
struct Evaluated {
  ParticleState<Kokkos::HostSpace> state;  // ax, ay: the stage's
  std::vector<double> nx, ny, ux, uy, has, kappa, volume;
  std::vector<double> ax, ay;  // the gathers'
};

template <class ExecSpace>
Evaluated evaluate_csf(const Scene& scene) {
  using Space = typename ExecSpace::memory_space;
  ParticleState<Space> state;
  deep_copy_state(state, build_particles(scene));
  const GaussianKernel kernel(scene.smoothing_length());
  const CellGrid grid =
      make_cell_grid(scene.domain, kernel.support(), scene.periodic_x, scene.periodic_y);
  CellList<ExecSpace> cells;
  cells.build_by_kind(grid, state);
  cells.reorder(state);
  auto mats = Kokkos::View<MaterialParams*, Kokkos::HostSpace>("materials", 1);
  const Material& m = scene.materials.at(0);
  mats(0) = make_material_params(m.density, m.sound_speed, m.eos_exponent, 0, 0);
  const auto materials = Kokkos::create_mirror_view_and_copy(Space(), mats);
  const int n = static_cast<int>(state.size());
  const auto fluid = cells.view(Segment::fluid);

  // The passes as gathers (a GPU's traversal), into this test's own cache and accelerations.
  const CsfField<Space> f = allocate_csf_field<Space>(state.size());
  const Kokkos::View<Real*, Space> ax("ax", n), ay("ay", n);
  const Kokkos::RangePolicy<ExecSpace> all(0, n);
  const Real w0 = kernel.value_sq(Real(0));
  Kokkos::parallel_for(all, CsfStart<Space>{f, state.mass, state.material, materials});
  gather_pairs<ExecSpace>("gradient",
                          ColourGradientPairs<GaussianKernel, Space>{kernel, state.x, state.y, f},
                          fluid, 0, n, true);
  Kokkos::parallel_for(all, CsfSmoothingStart<Space>{f, w0});
  gather_pairs<ExecSpace>(
      "smoothing", GradientSmoothingPairs<GaussianKernel, Space>{kernel, state.x, state.y, f},
      fluid, 0, n, true);
  Kokkos::parallel_for(all, CsfUnitNormal<Space>{f, 0.02 / kernel.h, w0});
  gather_pairs<ExecSpace>("curvature",
                          CurvaturePairs<GaussianKernel, Space>{kernel, state.x, state.y, f}, fluid,
                          0, n, true);
  Kokkos::parallel_for(all, CsfAcceleration<Space>{f, state.mass, ax, ay, sigma, kernel.h});

  // The term's stage, as a run builds it.
  TermStages<ExecSpace> stages;
  scene.terms.at(0)->append_stages(stages, scene);
  const StageContext<ExecSpace> ctx{
      state, fluid,     cells.view(Segment::solid),
      n,     materials, make_partner_data<ExecSpace>(materials, state),
      {},    0,         {},
      {}};
  Kokkos::deep_copy(state.ax, 0.0);
  Kokkos::deep_copy(state.ay, 0.0);
  for (const auto& stage : stages) stage->run(ctx);

  auto host = [](const auto& v) {
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
    return std::vector<double>(h.data(), h.data() + h.extent(0));
  };
  return {create_host_copy(state), host(f.nx),        host(f.ny),     host(f.ux), host(f.uy),
          host(f.has_normal),      host(f.curvature), host(f.volume), host(ax),   host(ay)};
}

template <class ExecSpace>
class CsfOperatorTest : public ::testing::Test {};
TYPED_TEST_SUITE(CsfOperatorTest, capsph::testing::Backends, capsph::testing::BackendName);

TYPED_TEST(CsfOperatorTest, DiscHasCurvatureOneOverR) {
  const double R = 20 * spacing;
  const Evaluated e = evaluate_csf<TypeParam>(
      csf_scene("min = [-1e-3, -1e-3]\nmax = [1e-3, 1e-3]\n",
                "[[block]]\nname = \"drop\"\nshape = \"disc\"\nmaterial = \"liquid\"\n"
                "center = [0.0, 0.0]\nradius = 5e-4\n",
                "disc.toml"));
  const auto& s = e.state;
  int with_normal = 0;
  double worst_alignment = 1, sum = 0, sum2 = 0, deepest = R;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!(e.has[i] > 0)) continue;
    const double r = std::hypot(s.x(i), s.y(i));
    ++with_normal;
    deepest = std::fmin(deepest, r);
    worst_alignment = std::fmin(worst_alignment, -(e.ux[i] * s.x(i) + e.uy[i] * s.y(i)) / r);
    const double k = e.kappa[i] * r;  // 1 on the circle through the particle
    sum += k;
    sum2 += k * k;
  }
  ASSERT_GT(with_normal, 0);
  const double mean = sum / with_normal, rms = std::sqrt(sum2 / with_normal - mean * mean);
  std::printf(
      "disc R = 20 L0: %d particles with a normal (down to r = %.2f R), nhat . (-rhat) >= "
      "%.5f, kappa r = %.4f +- %.4f\n",
      with_normal, deepest / R, worst_alignment, mean, rms);
  // The normal band reaches |nbar| h = 0.02, about 2-3 L0 inside the edge (docs/csf.md);
  // measured down to r = 0.84 R (3.2 L0).
  EXPECT_LT(deepest, R - 2 * spacing);
  EXPECT_GT(deepest, R - 4 * spacing);
  // Normals: the lattice's steps tilt them by a few degrees at most (measured cos >= 0.989).
  EXPECT_GT(worst_alignment, 0.98);
  // Curvature: within 3 % of 1/r on average (measured +2.2 %). A particle's own value scatters
  // by the order of 1/r on a lattice disc, whose steps turn the normals from particle to
  // particle (measured rms 0.84; the dynamics rounds the lattice into rings, docs/csf.md), so the
  // bound on the scatter is only a guard. A missing kernel-deficiency correction gives
  // kappa r ~ 0.5 (the band fills about half the support) and a wrong sign -1; both fail.
  EXPECT_NEAR(mean, 1.0, 0.03);
  EXPECT_LT(rms, 1.0);

  // The stage's force carries the curvature to the edge: kappa_s = (a . n) rho0 / (2 sigma |n|^2)
  // should be 1/R_edge on every particle with a normal, R_edge = sqrt(N / pi) L0 the radius of
  // the disc the lattice fills (measured: see the printed line; the scatter is the lattice's
  // steps, as for kappa r).
  const double r_edge = std::sqrt(s.size() / 3.14159265358979323846) * spacing;
  double edge_sum = 0, edge_sum2 = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!(e.has[i] > 0)) continue;
    const double n2 = e.nx[i] * e.nx[i] + e.ny[i] * e.ny[i];
    const double k = (s.ax(i) * e.nx[i] + s.ay(i) * e.ny[i]) * 1000.0 / (2 * sigma * n2) * r_edge;
    edge_sum += k;
    edge_sum2 += k * k;
  }
  const double edge_mean = edge_sum / with_normal;
  const double edge_rms = std::sqrt(edge_sum2 / with_normal - edge_mean * edge_mean);
  std::printf(
      "disc: edge curvature from the force kappa_s R_edge = %.4f +- %.4f (R_edge %.2f "
      "L0)\n",
      edge_mean, edge_rms, r_edge / spacing);
  // Within the Laplace test's 5 % (measured -3.4 %); without the correction to the edge the
  // force's curvature is that of the particle's own level line, 1/r, 4-8 % higher.
  EXPECT_NEAR(edge_mean, 1.0, 0.05);
  EXPECT_LT(edge_rms, 1.0);
}

TYPED_TEST(CsfOperatorTest, SlabSurfaceCarriesHalfTheColourJump) {
  // 40 columns x 24 rows, periodic in x, free at top and bottom.
  const Evaluated e = evaluate_csf<TypeParam>(
      csf_scene("min = [0.0, -1e-3]\nmax = [1e-3, 1e-3]\nperiodic_x = true\n",
                "[[block]]\nname = \"slab\"\nmaterial = \"liquid\"\nmin = [0.0, -3e-4]\n"
                "max = [1e-3, 3e-4]\n",
                "slab.toml"));
  double top = 0, kappa = 0;
  int columns = 40;
  for (std::size_t i = 0; i < e.state.size(); ++i) {
    if (e.state.y(i) > 0) top += e.volume[i] * e.ny[i];
    kappa = std::fmax(kappa, std::fabs(e.kappa[i]));
  }
  top /= columns * spacing;
  std::printf("slab: sum V n_y / L0 per column at the top surface %.5f, max |kappa| %.3e 1/m\n",
              top, kappa);
  // The continuum value is -1/2 (the colour falls from 1 to 1/2 at the edge); the lattice sum
  // of the Gaussian differs by its truncation (e^-9) and the lattice's quadrature (measured
  // -0.4992); 1 % is the margin, a quarter of the factor-2 force's error budget of the Laplace
  // test.
  EXPECT_NEAR(top, -0.5, 0.005);
  // A flat surface has no curvature: kappa vanishes to round-off against 1/L0 = 4e4 1/m.
  EXPECT_LT(kappa, 1e-6 / spacing);
}

TYPED_TEST(CsfOperatorTest, StageMatchesGathers) {
  const Evaluated e = evaluate_csf<TypeParam>(
      csf_scene("min = [-1e-3, -1e-3]\nmax = [1e-3, 1e-3]\n",
                "[[block]]\nname = \"drop\"\nshape = \"polygon\"\nmaterial = \"liquid\"\n"
                "vertices = [[-4e-4, -3e-4], [4e-4, -2e-4], [1e-4, 4e-4]]\n",
                "triangle.toml"));
  double worst = 0, largest = 0;
  for (std::size_t i = 0; i < e.state.size(); ++i) {
    worst = std::fmax(worst, std::hypot(e.state.ax(i) - e.ax[i], e.state.ay(i) - e.ay[i]));
    largest = std::fmax(largest, std::hypot(e.ax[i], e.ay[i]));
  }
  ASSERT_GT(largest, 0);
  // Two summation orders of ~50 terms: ~1e-14 relative (tests/forces/test_momentum_pairs.cpp's
  // reasoning), amplified by the unit normal's division and the curvature's ratio; 1e-9 still
  // sees a missing or wrong-signed share (order 1).
  EXPECT_LT(worst, 1e-9 * largest);
}

}  // namespace
