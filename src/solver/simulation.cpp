// Simulation<ExecSpace>: set-up, the step, time-step control and the first diagnosis.
// Instantiated for every backend of the build (core/execution_spaces.hpp; end of file).
// The physics the step runs lives in the stages (solver/force_stages.hpp) and the self-owned
// terms.
#include "solver/simulation.hpp"

#include "core/execution_spaces.hpp"
#include "integration/leapfrog.hpp"
#include "solver/force_stages.hpp"
#include "scene/physics_term.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace capsph {

namespace {

// Largest compression max(rho / rho0) - 1 of a fluid particle (rho0: the EOS reference).
template <class MemorySpace>
struct MaxCompression {
  Kokkos::View<const Real*, MemorySpace> rho;
  Kokkos::View<const int*, MemorySpace> kind, material;
  MaterialTable<MemorySpace> materials;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, Real& m) const {
    if (kind(i) != static_cast<int>(ParticleKind::fluid)) return;
    const Real c = rho(i) * materials(material(i)).inv_rho0 - 1;
    if (c > m) m = c;
  }
};

// Weak compressibility keeps |drho/rho| ~ (V/c)^2: 1 % at c = 10 V_max, the usual choice.
// Capillary scenes sit near 3 % (the cohesion compresses the drop) and pass 5 % for a few steps
// while a lattice relaxes (the quick tube: 5.003 % at step 14), so the warning starts at 10 %,
// the compression of c = 3.2 V_max.
constexpr Real compression_warning = 0.10;
constexpr const char* compression_warning_prefix = "fluid compressed by ";

template <class MemorySpace>
struct MaxAcceleration {
  Kokkos::View<const Real*, MemorySpace> ax, ay;
  Kokkos::View<const int*, MemorySpace> kind;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, Real& m) const {
    if (kind(i) != static_cast<int>(ParticleKind::fluid)) return;
    const Real a2 = ax(i) * ax(i) + ay(i) * ay(i);
    // NaN fails every comparison: map it to +inf so the maximum reports it.
    const Real v = (a2 == a2) ? a2 : math::infinity();
    if (v > m) m = v;
  }
};

}  // namespace

template <class ExecSpace>
Simulation<ExecSpace>::~Simulation() = default;
template <class ExecSpace>
Simulation<ExecSpace>::Simulation(Simulation&&) noexcept = default;

template <class ExecSpace>
Simulation<ExecSpace>::Simulation(const Scene& scene,
                                  const ParticleState<Kokkos::HostSpace>& initial)
    : Simulation(scene, initial, SetUpOnly{}) {
  build_neighbours();
  evaluate_forces();
  update_time_step();
}

template <class ExecSpace>
Simulation<ExecSpace>::Simulation(const Scene& scene, const ParticleState<Kokkos::HostSpace>& state,
                                  const RestartPoint& point)
    : Simulation(scene, state, SetUpOnly{}) {
  if (!(point.dt > 0) || point.steps < 0)
    throw std::invalid_argument("restart point with dt = " + std::to_string(point.dt) +
                                " s, steps = " + std::to_string(point.steps));
  time_ = point.time;
  steps_ = point.steps;
  dt_ = point.dt;
  warned_fixed_dt_ = point.warned_fixed_dt;
  // The list the run had: binned where it binned them, in the stored order (no reorder).
  const bool binned =
      point.binned_x.size() == state.size() && point.binned_y.size() == state.size();
  build_neighbours(binned ? &point : nullptr);
  warnings_ = point.warnings;
  for (const std::string& w : warnings_)
    if (w.find(compression_warning_prefix) != std::string::npos) warned_compression_ = true;
  // max |a| and the limits of the stored accelerations (messages only; dt is restored as is).
  measure_max_acceleration();
  limit_inputs_.max_acceleration = max_acceleration_;
  limits_ = time_step_limits(limit_inputs_);
}

template <class ExecSpace>
Simulation<ExecSpace>::Simulation(const Scene& scene,
                                  const ParticleState<Kokkos::HostSpace>& initial, SetUpOnly)
    : scene_(scene), cutoff_(capsph::interaction_cutoff(scene)) {
  deep_copy_state(state_, initial);
  partners_ = allocate_partner_data<memory_space>(state_.size());

  // Materials and the limits that depend only on them.
  auto mats = Kokkos::View<MaterialParams*, Kokkos::HostSpace>("materials", scene.materials.size());
  const Real h = scene.smoothing_length();
  limit_inputs_.h = h;
  const Real lattice_sum = with_smoothing_kernel(
      scene.kernel, h, [&](auto kernel) { return lattice_kernel_sum(kernel, scene.spacing); });
  for (std::size_t k = 0; k < scene.materials.size(); ++k) {
    const Material& m = scene.materials[k];
    mats(k) = make_material_params(m.density, m.sound_speed, m.eos_exponent, m.background_pressure,
                                   m.viscosity, lattice_sum);
    limit_inputs_.max_sound_speed = std::fmax(limit_inputs_.max_sound_speed, m.sound_speed);
    if (scene.laminar_viscosity)
      limit_inputs_.max_kinematic_viscosity =
          std::fmax(limit_inputs_.max_kinematic_viscosity, m.viscosity / m.density);
  }
  materials_ = Kokkos::View<MaterialParams*, memory_space>("capsph::materials", mats.extent(0));
  Kokkos::deep_copy(materials_, mats);

  // One motion entry per group; groups without a motion stay fixed (zero profile).
  auto motions = Kokkos::View<PrescribedMotion*, Kokkos::HostSpace>("motions", scene.groups.size());
  for (const Motion& m : scene.motions) {
    for (std::size_t g = 0; g < scene.groups.size(); ++g) {
      if (scene.groups[g] != m.group) continue;
      motions(g) = PrescribedMotion{m.velocity[0], m.velocity[1], m.start, m.stop, m.ramp};
    }
  }
  motions_ = Kokkos::View<PrescribedMotion*, memory_space>("capsph::motions", motions.extent(0));
  Kokkos::deep_copy(motions_, motions);

  for (const auto& term : scene.terms) {
    const TermTimeStepLimit limit = term->time_step_limit(scene);
    if (limit.seconds > 0 &&
        (limit_inputs_.term_limit == 0 || limit.seconds < limit_inputs_.term_limit)) {
      limit_inputs_.term_limit = limit.seconds;
      limit_inputs_.term_limit_name = limit.name;
    }
  }

  // Cells half the SPH support high and a quarter wide: the SPH loops then scan about 4.5
  // support^2 of candidates per particle instead of 9 (cell_grid.hpp, docs/performance.md); the
  // longer-ranged capillary loops walk more.
  // The grid holds every search: the largest cut-off plus the skin (docs/solver.md).
  const Real support = smoothing_support_factor(scene.kernel) * h;
  skin_ = scene.skin_over_spacing * scene.spacing;
  cells_.set_skin(skin_);
  grid_ = make_cell_grid(scene.domain, cutoff_ + skin_, scene.periodic_x, scene.periodic_y,
                         support / columns_per_support, support / cells_per_support);
  stages_ = make_force_stages<ExecSpace>(scene);
  for (std::size_t i = 0; i < initial.size(); ++i)
    n_fluid_ += initial.kind(i) == static_cast<int>(ParticleKind::fluid);
}

template <class ExecSpace>
void Simulation<ExecSpace>::build_neighbours(const RestartPoint* binned) {
  ++builds_;
  if (binned) {
    // The state is in the order that binning gave it: the list comes out in the same order.
    const auto bx = Kokkos::create_mirror_view_and_copy(
        memory_space(), Kokkos::View<const Real*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>(
                            binned->binned_x.data(), binned->binned_x.size()));
    const auto by = Kokkos::create_mirror_view_and_copy(
        memory_space(), Kokkos::View<const Real*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>(
                            binned->binned_y.data(), binned->binned_y.size()));
    cells_.rebin_by_kind(grid_, state_, bx, by);
  } else {
    const CellListReport report = cells_.build_by_kind(grid_, state_);
    if (report.outside_count > 0) report_outside(report);
    cells_.reorder(state_);  // the pair loops read the state in cell order
  }
  // What depends on the order: the partner data, and where fluid meets solid, for every search
  // until the next build (so within the largest cut-off plus the skin), found from where the
  // particles were binned: a restart, binned where the run was, finds the same contacts (the
  // solids outside them keep their last density and pressure, which the output shows).
  fill_partner_data<ExecSpace>(partners_, materials_, state_);
  contacts_.build(cells_.view(Segment::fluid), cells_.binned_x(), cells_.binned_y(), n_fluid_,
                  static_cast<int>(state_.size()), cutoff_ + skin_);
}

template <class ExecSpace>
void Simulation<ExecSpace>::report_outside(const CellListReport& report) const {
  auto host = host_state();
  const int i = report.first_outside;
  std::ostringstream msg;
  msg << "step " << steps_ << ", t = " << time_ << " s: " << report.outside_count
      << " particle(s) left the domain [" << grid_.x0 << ", " << grid_.x0 + grid_.length_x
      << "] x [" << grid_.y0 << ", " << grid_.y0 + grid_.length_y << "] m; first: id " << host.id(i)
      << " at (" << host.x(i) << ", " << host.y(i) << ") with velocity (" << host.vx(i) << ", "
      << host.vy(i) << ") m/s. Enlarge [domain] or check walls, the time "
      << "step (" << dt_ << " s, limit " << limits_.smallest() << " s: " << limits_.binding()
      << ") and the sound speed.";
  throw DivergenceError(msg.str());
}

template <class ExecSpace>
void Simulation<ExecSpace>::measure_max_acceleration() {
  Real max_a2 = 0;
  Kokkos::parallel_reduce(
      "capsph::max_acceleration", Kokkos::RangePolicy<ExecSpace>(0, state_.size()),
      MaxAcceleration<memory_space>{state_.ax, state_.ay, state_.kind}, Kokkos::Max<Real>(max_a2));
  max_acceleration_ = std::sqrt(max_a2);
}

template <class ExecSpace>
void Simulation<ExecSpace>::evaluate_forces() {
  const StageContext<ExecSpace> ctx{state_,
                                    cells_.view(Segment::fluid),
                                    cells_.view(Segment::solid),
                                    n_fluid_,
                                    materials_,
                                    partners_,
                                    motions_,
                                    time_,
                                    contacts_.fluid(),
                                    contacts_.solid()};
  for (const auto& stage : stages_) stage->run(ctx);
  measure_max_acceleration();
  if (!std::isfinite(max_acceleration_)) diagnose_nonfinite();
  if (!warned_compression_) check_compression();
}

template <class ExecSpace>
void Simulation<ExecSpace>::check_compression() {
  Real compression = 0;
  Kokkos::parallel_reduce(
      "capsph::max_compression", Kokkos::RangePolicy<ExecSpace>(0, state_.size()),
      MaxCompression<memory_space>{state_.rho, state_.kind, state_.material, materials_},
      Kokkos::Max<Real>(compression));
  if (!(compression > compression_warning)) return;
  std::ostringstream msg;
  msg << "step " << steps_ << ", t = " << time_ << " s: " << compression_warning_prefix
      << 100 * compression << " % (max rho/rho0 - 1), above the " << 100 * compression_warning
      << " % weak compressibility allows (it expects (V/c)^2, 1 % at c = 10 V_max): the sound "
      << "speed (largest c = " << limit_inputs_.max_sound_speed << " m/s) is too low for the "
      << "flow, or surface tension or walls compress the fluid more than c can resist; raise c "
      << "(the time step falls as 1/c)";
  warnings_.push_back(msg.str());
  warned_compression_ = true;
}

template <class ExecSpace>
void Simulation<ExecSpace>::update_time_step() {
  limit_inputs_.max_acceleration = max_acceleration_;
  limits_ = time_step_limits(limit_inputs_);
  const Real limit = scene_.dt_safety * limits_.smallest();
  if (scene_.dt > 0) {
    dt_ = scene_.dt;
    if (dt_ > limit && !warned_fixed_dt_) {
      std::ostringstream msg;
      msg << "fixed dt = " << dt_ << " s exceeds the " << limits_.binding() << " limit " << limit
          << " s (first at step " << steps_ << ", t = " << time_ << " s)";
      warnings_.push_back(msg.str());
      warned_fixed_dt_ = true;
    }
    return;
  }
  dt_ = limit;
  if (!(dt_ > 0) || !std::isfinite(dt_)) {
    std::ostringstream msg;
    msg << "step " << steps_ << ", t = " << time_ << " s: time step collapsed to " << dt_ << " s ("
        << limits_.binding() << ", max |a| = " << max_acceleration_ << " m/s^2)";
    throw DivergenceError(msg.str());
  }
}

template <class ExecSpace>
void Simulation<ExecSpace>::step() {
  Kokkos::Profiling::pushRegion("capsph::step");
  using LF = Leapfrog<memory_space>;
  const bool relaxing = time_ < scene_.relax_time && scene_.relax_damping > 0;
  const Real damping = relaxing ? std::exp(-0.5 * scene_.relax_damping * dt_) : 1;
  // Built over the current views each time: a reorder permutes (swaps) the field views.
  auto integrator = [&] {
    return LF{state_.x,
              state_.y,
              state_.vx,
              state_.vy,
              state_.ax,
              state_.ay,
              state_.kind,
              state_.group,
              motions_,
              dt_,
              time_,
              damping,
              scene_.precision == Precision::float_};
  };
  using KickPolicy = Kokkos::RangePolicy<ExecSpace, typename LF::Kick>;
  using DriftPolicy = Kokkos::RangePolicy<ExecSpace, typename LF::Drift>;
  Kokkos::parallel_for("capsph::kick", KickPolicy(0, state_.size()), integrator());
  Kokkos::parallel_for("capsph::drift", DriftPolicy(0, state_.size()), integrator());
  time_ += dt_;
  ++steps_;

  // The list stays valid while no particle has moved more than half the skin since it was
  // binned (no skin: rebuilt every step).
  if (!(skin_ > 0) || !(cells_.max_displacement(state_) <= 0.5 * skin_)) build_neighbours();
  evaluate_forces();
  Kokkos::parallel_for("capsph::kick", KickPolicy(0, state_.size()), integrator());
  update_time_step();
  Kokkos::Profiling::popRegion();
}

template <class ExecSpace>
RestartPoint Simulation<ExecSpace>::restart_point() const {
  RestartPoint p{time_, steps_, dt_, warned_fixed_dt_, warnings_, {}, {}};
  const auto bx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), cells_.binned_x());
  const auto by = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), cells_.binned_y());
  p.binned_x.assign(bx.data(), bx.data() + bx.extent(0));
  p.binned_y.assign(by.data(), by.data() + by.extent(0));
  return p;
}

template <class ExecSpace>
ParticleState<Kokkos::HostSpace> Simulation<ExecSpace>::host_state() const {
  ParticleState<Kokkos::HostSpace> host;
  visit_fields(
      [](const char*, auto& h, const auto& d) {
        h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d);
      },
      host, state_);
  return host;
}

template <class ExecSpace>
void Simulation<ExecSpace>::diagnose_nonfinite() const {
  auto h = host_state();
  std::ostringstream msg;
  msg << "step " << steps_ << ", t = " << time_ << " s: non-finite values";
  int shown = 0;
  for (std::size_t i = 0; i < h.size() && shown < 5; ++i) {
    const bool bad = !std::isfinite(h.x(i)) || !std::isfinite(h.y(i)) || !std::isfinite(h.vx(i)) ||
                     !std::isfinite(h.vy(i)) || !std::isfinite(h.ax(i)) ||
                     !std::isfinite(h.ay(i)) || !std::isfinite(h.rho(i)) || !std::isfinite(h.p(i));
    if (!bad) continue;
    msg << (shown ? "; " : " at particle ") << "id " << h.id(i) << " (" << h.x(i) << ", " << h.y(i)
        << ") rho " << h.rho(i) << " p " << h.p(i);
    ++shown;
  }
  msg << ". Likely cause: dt = " << dt_ << " s against the " << limits_.binding() << " limit "
      << limits_.smallest() << " s, or a sound speed below 10 V_max.";
  throw DivergenceError(msg.str());
}

#define CAPSPH_INSTANTIATE_SIMULATION(Space) template class Simulation<Space>;
CAPSPH_FOR_EACH_EXECUTION_SPACE(CAPSPH_INSTANTIATE_SIMULATION)

}  // namespace capsph
