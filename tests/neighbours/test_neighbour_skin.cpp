// Neighbour lists kept while they hold (docs/solver.md, Neighbour lists with a skin): on a
// coarse dam break, whose particles move up to a few hundredths of a spacing per step, a run with
// a skin of 0.2 L0 rebuilds its list far less often than every step, every pair within the
// cut-off at any step was within cut-off + skin where the particles were binned (brute force
// over all pairs), and the run agrees with the same run rebuilt every step to round-off.
#include "scene/particle_builder.hpp"
#include "scene/scene_reader.hpp"
#include "solver/simulation.hpp"
#include "support/backends.hpp"
#include "support/case_files.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace {

using namespace capsph;
using HostState = ParticleState<Kokkos::HostSpace>;

constexpr int steps = 400;

Scene coarse_dam_break(double skin) {
  return read_scene(
      capsph::testing::case_path("dam_break.toml"),
      {"discretisation.spacing=0.05", "domain.min=[-0.2, -0.2]", "domain.max=[4.2, 5.0]",
       "discretisation.skin_over_spacing=" + std::to_string(skin)});
}

// The largest distance over all pairs (brute force) of the pairs within `cutoff` now that were
// farther apart than `cutoff + skin` at the last build, over `cutoff + skin` (0 when none).
double worst_missed_pair(const HostState& s, const RestartPoint& p, double cutoff, double skin) {
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const double r = std::hypot(s.x(i) - s.x(j), s.y(i) - s.y(j));
      const double r0 = std::hypot(p.binned_x[i] - p.binned_x[j], p.binned_y[i] - p.binned_y[j]);
      if (r < cutoff && r0 > cutoff + skin) worst = std::max(worst, r0 / (cutoff + skin));
    }
  return worst;
}

std::map<long, std::array<double, 4>> by_id(const HostState& s) {
  std::map<long, std::array<double, 4>> m;
  for (std::size_t i = 0; i < s.size(); ++i) m[s.id(i)] = {s.x(i), s.y(i), s.vx(i), s.vy(i)};
  return m;
}

template <class ExecSpace>
class NeighbourSkinTest : public ::testing::Test {};
TYPED_TEST_SUITE(NeighbourSkinTest, capsph::testing::Backends, capsph::testing::BackendName);

TYPED_TEST(NeighbourSkinTest, KeptListMissesNoPairAndMatchesRebuildingEveryStep) {
  const Scene with_skin = coarse_dam_break(0.2), without = coarse_dam_break(0);
  Simulation<TypeParam> kept(with_skin, build_particles(with_skin));
  Simulation<TypeParam> rebuilt(without, build_particles(without));
  const double skin = 0.2 * with_skin.spacing, cutoff = kept.interaction_cutoff();
  for (int k = 0; k < steps; ++k) {
    kept.step();
    rebuilt.step();
    if (k % 10 == 9) {
      EXPECT_EQ(worst_missed_pair(kept.host_state(), kept.restart_point(), cutoff, skin), 0)
          << "step " << k;
    }
  }
  // Reused: the fastest particles move up to about 0.01 L0 per step here, so the list holds
  // for some ten steps (measured: 23 builds in 400 steps); rebuilding every step, or never,
  // fails one of these.
  EXPECT_GT(kept.neighbour_builds(), 2);
  EXPECT_LT(kept.neighbour_builds(), steps / 3);
  EXPECT_GE(rebuilt.neighbour_builds(), steps);
  // The same pairs enter every sum, in another order: the runs differ by round-off, grown
  // over 400 steps of a falling column. Tolerance: 1e-9 of the column's height (2 m) and of
  // the fastest speed; measured: 6e-15 and 1.3e-12 of them (a list kept past half the skin,
  // tried, misses pairs within the cut-off, which the brute-force check above catches).
  const auto a = by_id(kept.host_state()), b = by_id(rebuilt.host_state());
  ASSERT_EQ(a.size(), b.size());
  double vmax = 0, dx = 0, dv = 0;
  for (const auto& [id, s] : b) {
    const auto& t = a.at(id);
    vmax = std::max(vmax, std::hypot(s[2], s[3]));
    dx = std::max({dx, std::fabs(s[0] - t[0]), std::fabs(s[1] - t[1])});
    dv = std::max({dv, std::fabs(s[2] - t[2]), std::fabs(s[3] - t[3])});
  }
  std::printf("builds %ld of %d steps; max |dx| %.3e m, max |dv| %.3e of %.3e m/s\n",
              kept.neighbour_builds(), steps, dx, dv, vmax);
  ASSERT_GT(vmax, 0.1);  // the column has started to fall
  EXPECT_LT(dx, 1e-9 * 2.0);
  EXPECT_LT(dv, 1e-9 * vmax);
}

}  // namespace
