// The smooth interfacial viscous force (kernels/walls/smooth_interfacial_viscosity.hpp,
// docs/walls.md) on one liquid particle sliding over a flat solid lattice:
//  - in contact (one spacing off the first solid row, or closer) it is -2 eta* N_c (v_l - v_s)
//    at every place along the lattice, where the method's per-pair form counts 3 or 4 partners
//    depending on that place (the jumps this form removes);
//  - further off it falls continuously and monotonically to zero at the cut-off L0^S.
// Tolerances: the contact force is a ratio of two sums of ~10 weights, exact to ~10 eps relative,
// so 1e-12; continuity is checked on steps of 0.01 L0, against the largest change the weight's
// slope allows over one step (|dw/dq| <= 2 for q in [0, 1], times the ~10 solids in reach).
#include "walls/smooth_interfacial_viscosity.hpp"
#include "support/backends.hpp"

#include <cmath>
#include <vector>

namespace {

using namespace capsph;

constexpr double L0 = 1e-4, eta = 2e-3, mass = 1e-5, speed = 0.01;

template <class ExecSpace>
class SmoothInterfacialViscosityTest : public ::testing::Test {};
TYPED_TEST_SUITE(SmoothInterfacialViscosityTest, capsph::testing::Backends,
                 capsph::testing::BackendName);

// ax of one liquid particle at (phase L0, height L0) above the first of five solid rows
// (y = 0, -L0, ...), moving at +speed along x over solids at rest, with cut-off R (in L0).
template <class ExecSpace>
double drag(double phase, double height, double cutoff_in_spacings) {
  using Space = typename ExecSpace::memory_space;
  const int columns = 30, rows = 5;
  ParticleState<Kokkos::HostSpace> host(columns * rows + 1);
  int k = 0;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i, ++k) {
      host.x(k) = (i + 0.5) * L0;
      host.y(k) = -j * L0;
      host.kind(k) = static_cast<int>(ParticleKind::solid);
      host.mass(k) = mass;
      host.id(k) = k;
    }
  host.x(k) = (columns / 2 + 0.5 + phase) * L0;
  host.y(k) = height * L0;
  host.vx(k) = speed;
  host.kind(k) = static_cast<int>(ParticleKind::fluid);
  host.mass(k) = mass;
  host.id(k) = k;
  ParticleState<Space> s;
  deep_copy_state(s, host);
  const double cutoff = cutoff_in_spacings * L0;
  const CellGrid grid = make_cell_grid(Box{0, -6 * L0, columns * L0, 6 * L0}, cutoff, true, false);
  CellList<ExecSpace> cells;
  cells.build_by_kind(grid, s);
  cells.reorder(s);  // the liquid particle first
  const InterfacialContact contact = interfacial_contact(cutoff_in_spacings);
  gather_pairs<ExecSpace>(
      "interfacial",
      SmoothInterfacialViscosity<Space>{s.x, s.y, s.vx, s.vy, s.mass, s.ax, s.ay, eta, cutoff,
                                        contact.count, contact.weight},
      cells.view(Segment::solid), 0, 1, false);
  const auto out = create_host_copy(s);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out.kind(i) == static_cast<int>(ParticleKind::fluid)) return out.ax(i);
  return std::nan("");
}

// The method's partners within R of a point at (phase, height) over the lattice above.
int per_pair_count(double phase, double height, double cutoff_in_spacings) {
  int n = 0;
  for (int j = 0; j < 5; ++j)
    for (int i = -10; i <= 10; ++i) {
      const double dx = i - phase, dy = height + j;
      if (std::sqrt(dx * dx + dy * dy) <= cutoff_in_spacings) ++n;
    }
  return n;
}

TYPED_TEST(SmoothInterfacialViscosityTest, InContactEveryPlaceTakesTheMeanPerPairForce) {
  for (const double cutoff : {2.0, 3.0}) {
    const double expected = -2 * eta * interfacial_contact(cutoff).count * speed / mass;
    int fewest = 1000, most = 0;
    for (const double height : {0.9, 0.97, 1.0})
      for (int f = 0; f < 10; ++f) {
        const double phase = 0.1 * f;
        EXPECT_NEAR(drag<TypeParam>(phase, height, cutoff), expected, 1e-12 * std::fabs(expected))
            << "cut-off " << cutoff << " L0, phase " << phase << ", height " << height;
        fewest = std::min(fewest, per_pair_count(phase, height, cutoff));
        most = std::max(most, per_pair_count(phase, height, cutoff));
      }
    EXPECT_GE(most - fewest, 1) << "the per-pair form's count would not jump";
  }
  // N_c at R = 2 L0: the sites with |dx| <= sqrt(3) in the first row, 2 sqrt(3) on average.
  EXPECT_NEAR(interfacial_contact(2.0).count, 2 * std::sqrt(3.0), 1e-12);
}

TYPED_TEST(SmoothInterfacialViscosityTest, FallsContinuouslyToZeroAtTheCutoff) {
  const double cutoff = 2.0, step = 0.01;
  const InterfacialContact c = interfacial_contact(cutoff);
  // |d a / d height| <= 2 eta N_c speed / (S_c m) x |d S / d height|, and |dS/dh| <= 10 x 2 / R.
  const double bound = 2 * eta * c.count * speed / (c.weight * mass) * 10 * 2 / cutoff * step;
  double previous = drag<TypeParam>(0.3, 1.0, cutoff);
  for (double height = 1.0 + step; height < cutoff + 0.05; height += step) {
    const double now = drag<TypeParam>(0.3, height, cutoff);
    EXPECT_LE(std::fabs(now - previous), bound) << "height " << height;
    EXPECT_GE(now, previous - 1e-15) << "height " << height;  // a drag (< 0) that weakens
    previous = now;
  }
  EXPECT_EQ(drag<TypeParam>(0.3, cutoff + 0.01, cutoff), 0.0);
}

}  // namespace
