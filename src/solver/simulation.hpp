#pragma once
// A running WCSPH simulation of one scene on one Kokkos backend: owns the particle state, the
// neighbour search and the clock, and advances the state by kick-drift-kick steps.
#include "core/time_step.hpp"
#include "eos/material_params.hpp"
#include "forces/partner_data.hpp"
#include "motion/prescribed_motion.hpp"
#include "neighbours/cell_list.hpp"
#include "neighbours/contact_lists.hpp"
#include "scene/scene.hpp"
#include "smoothing/smoothing_kernel.hpp"
#include "state/particle_state.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace capsph {

// A run that cannot go on (NaN, particle out of the domain, time step collapse); the message
// is the diagnosis.
struct DivergenceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What a Simulation holds besides the particles and the scene: enough, with the state in its
// current order, to continue a run bit for bit (solver/checkpoint.hpp stores it).
struct RestartPoint {
  Real time = 0;
  long steps = 0;
  Real dt = 0;  // the step the next step() takes (before the driver's limit_next_step)
  bool warned_fixed_dt = false;
  std::vector<std::string> warnings;
  // Where the particles were binned at the last neighbour build, in the state's order: the
  // continued run rebuilds the same list and rebuilds it again when the uninterrupted run would
  // (empty: bin anew, as at a start).
  std::vector<Real> binned_x, binned_y;
};

template <class ExecSpace>
class ForceStage;

template <class ExecSpace>
class Simulation {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using State = ParticleState<memory_space>;

  // Starts a run: reorders the particles into cell order and evaluates the forces.
  Simulation(const Scene& scene, const ParticleState<Kokkos::HostSpace>& initial);
  // Continues a run from `state` (as state() held it at `point`, accelerations included) without
  // reordering or evaluating forces: a reorder would change the summation order of every later
  // step, so only keeping the order reproduces the uninterrupted run bit for bit. The scene may
  // differ from the one the state was run with (capsph run --start-from): its first half-kick
  // then uses the other scene's last accelerations, as a restart would.
  Simulation(const Scene& scene, const ParticleState<Kokkos::HostSpace>& state,
             const RestartPoint& point);
  ~Simulation();
  Simulation(Simulation&&) noexcept;

  // Advances one step of dt(); afterwards dt() is the step the next call takes.
  // Throws DivergenceError with a diagnosis when the state stops being valid.
  void step();

  // Shortens the next step to at most max_dt (to land exactly on an end or output time).
  void limit_next_step(Real max_dt) {
    if (max_dt > 0 && max_dt < dt_) dt_ = max_dt;
  }

  Real time() const { return time_; }
  long steps() const { return steps_; }
  Real dt() const { return dt_; }
  const TimeStepLimits& limits() const { return limits_; }
  const State& state() const { return state_; }
  State& state() { return state_; }
  const Scene& scene() const { return scene_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  RestartPoint restart_point() const;

  // Neighbour builds so far (the cell list is reused while no particle has moved more than
  // half the skin since the last, docs/solver.md).
  long neighbour_builds() const { return builds_; }
  // The largest interaction distance of the scene's stages (the list's reach is this + the skin).
  Real interaction_cutoff() const { return cutoff_; }

  // Host view of the state: no copy on host backends.
  ParticleState<Kokkos::HostSpace> host_state() const;

  // Largest |a| of a fluid particle at the last force evaluation (+inf if any is not finite).
  Real max_acceleration() const { return max_acceleration_; }

 private:
  struct SetUpOnly {};
  // Parameters, materials, motions and the grid; the public constructors finish the set-up.
  Simulation(const Scene& scene, const ParticleState<Kokkos::HostSpace>& state, SetUpOnly);
  // Bins the particles (from `binned` positions when given: a restart), puts the state into
  // cell order and rebuilds what depends on the order: partner data, contact lists.
  void build_neighbours(const RestartPoint* binned = nullptr);
  [[noreturn]] void report_outside(const CellListReport& report) const;
  void evaluate_forces();
  void measure_max_acceleration();  // sets max_acceleration_ (+inf if any is not finite)
  void check_compression();         // one warning when the fluid compresses beyond WCSPH's bound
  void update_time_step();
  [[noreturn]] void diagnose_nonfinite() const;

  Scene scene_;
  Real cutoff_ = 0;  // interaction_cutoff(scene_), solver/force_stages.hpp
  State state_;
  CellGrid grid_;
  CellList<ExecSpace> cells_;
  Kokkos::View<MaterialParams*, memory_space> materials_;
  Kokkos::View<PrescribedMotion*, memory_space> motions_;
  PartnerData<memory_space> partners_;
  std::vector<std::unique_ptr<ForceStage<ExecSpace>>> stages_;  // solver/force_stages.hpp
  ContactLists<ExecSpace> contacts_;                            // rebuilt with the cell list
  int n_fluid_ = 0;  // fluid particles, first in the state's (cell list's) order
  Real skin_ = 0;    // of the cell list (m)
  long builds_ = 0;

  Real time_ = 0;
  long steps_ = 0;
  Real dt_ = 0;
  Real max_acceleration_ = 0;
  TimeStepLimits limits_;
  TimeStepInputs limit_inputs_;
  std::vector<std::string> warnings_;
  bool warned_fixed_dt_ = false;
  bool warned_compression_ = false;  // restored from warnings_ on a restart
};

}  // namespace capsph
