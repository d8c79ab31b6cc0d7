// The pair loops' partner data (kernels/forces/partner_data.hpp): every particle's sound speed
// and viscosity must be its material's, bit for bit (they are copies), its fluid flag 1 for
// fluid and 0 for solid and its material id the id as a Real, also after the state is permuted
// (the solver refills after every reorder). Exact comparisons: nothing is computed, only copied.
#include "forces/partner_data.hpp"
#include "state/permute.hpp"
#include "support/backends.hpp"

#include <vector>

namespace {

using namespace capsph;

template <class ExecSpace>
class PartnerDataTest : public ::testing::Test {};
TYPED_TEST_SUITE(PartnerDataTest, capsph::testing::Backends, capsph::testing::BackendName);

// Three materials with distinct sound speeds and viscosities; particle k has material k % 3
// and is solid when k % 4 == 3, so every material occurs with both kinds.
constexpr int particles = 24;

Kokkos::View<MaterialParams*, Kokkos::HostSpace> three_materials() {
  Kokkos::View<MaterialParams*, Kokkos::HostSpace> m("materials", 3);
  m(0) = make_material_params(1000, 20, 7, 0, 1e-3);
  m(1) = make_material_params(1260, 35, 7, 0, 1.5);
  m(2) = make_material_params(800, 50, 7, 10, 0);
  return m;
}

template <class Space>
ParticleState<Space> labelled_state() {
  ParticleState<Kokkos::HostSpace> host(particles);
  for (int k = 0; k < particles; ++k) {
    host.material(k) = k % 3;
    host.kind(k) = static_cast<int>(k % 4 == 3 ? ParticleKind::solid : ParticleKind::fluid);
    host.id(k) = k;
  }
  ParticleState<Space> state;
  deep_copy_state(state, host);
  return state;
}

template <class Space>
void expect_copies_of_materials(const PartnerData<Space>& data, const ParticleState<Space>& s) {
  const auto table = three_materials();
  const auto c = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), data.sound_speed);
  const auto mu = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), data.viscosity);
  const auto fluid = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), data.fluid);
  const auto material = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), data.material);
  const auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.id);
  for (int k = 0; k < particles; ++k) {
    const int original = id(k);  // material and kind follow from the original position
    EXPECT_EQ(c(k), table(original % 3).sound_speed) << "particle " << original;
    EXPECT_EQ(mu(k), table(original % 3).viscosity) << "particle " << original;
    EXPECT_EQ(fluid(k), original % 4 == 3 ? 0.0 : 1.0) << "particle " << original;
    EXPECT_EQ(material(k), static_cast<double>(original % 3)) << "particle " << original;
  }
}

TYPED_TEST(PartnerDataTest, CopiesEachParticlesMaterialAndKind) {
  using Space = typename TypeParam::memory_space;
  const ParticleState<Space> state = labelled_state<Space>();
  const auto table = three_materials();
  const auto materials = Kokkos::create_mirror_view_and_copy(Space(), table);
  expect_copies_of_materials(make_partner_data<TypeParam>(MaterialTable<Space>(materials), state),
                             state);
}

TYPED_TEST(PartnerDataTest, FollowsThePermutedState) {
  using Space = typename TypeParam::memory_space;
  ParticleState<Space> state = labelled_state<Space>();
  const auto materials = Kokkos::create_mirror_view_and_copy(Space(), three_materials());
  const auto data = allocate_partner_data<Space>(state.size());
  fill_partner_data<TypeParam>(data, MaterialTable<Space>(materials), state);

  // A permutation that moves every particle: new position k holds old 7k mod 24 (7 and 24 are
  // coprime).
  Kokkos::View<int*, Kokkos::HostSpace> perm("perm", particles);
  for (int k = 0; k < particles; ++k) perm(k) = (7 * k) % particles;
  const auto device_perm = Kokkos::create_mirror_view_and_copy(Space(), perm);
  StatePermuter<TypeParam> permuter;
  permuter.apply(state, device_perm);

  fill_partner_data<TypeParam>(data, MaterialTable<Space>(materials), state);
  expect_copies_of_materials(data, state);
}

}  // namespace
