// The interfacial viscous force as a self-owned term (docs/method.md section 5, docs/walls.md):
// the [interfacial_viscosity] table, its description, its cut-off L0^S, the drag's time-step
// limit and its stage on every backend, in either form: per_pair, the method's -2 eta* (v_l - v_s)
// per liquid-solid pair within L0^S (kernels/walls/interfacial_drag_pairs.hpp); smooth, the same
// force with each pair kernel-weighted so that it does not jump with the lattice
// (kernels/walls/smooth_interfacial_viscosity.hpp). Both are gathered by the fluid particles over
// their solid partners.
#include "core/toml_text.hpp"
#include "scene/physics_term.hpp"
#include "scene/scene_toml.hpp"
#include "walls/interfacial_drag_pairs.hpp"
#include "walls/smooth_interfacial_viscosity.hpp"

#include <cmath>
#include <memory>

namespace capsph {

namespace {

template <class ExecSpace, class S>
class PerPairStage final : public ForceStage<ExecSpace> {
 public:
  PerPairStage(Real eta, Real cutoff) : eta_(eta), cutoff_(cutoff) {}
  void run(const StageContext<ExecSpace>& ctx) const override {
    auto& s = ctx.state;
    fluid_solid_pairs<ExecSpace>("capsph::interfacial_viscosity",
                                 InterfacialDragPairs<typename ExecSpace::memory_space, S>{
                                     {s.ax, s.ay}, eta_, cutoff_, s.x, s.y, s.vx, s.vy, s.mass},
                                 ctx);
  }

 private:
  Real eta_, cutoff_;
};

template <class ExecSpace>
class SmoothStage final : public ForceStage<ExecSpace> {
 public:
  SmoothStage(Real eta, Real cutoff, const InterfacialContact& contact)
      : eta_(eta), cutoff_(cutoff), contact_(contact) {}
  void run(const StageContext<ExecSpace>& ctx) const override {
    auto& s = ctx.state;
    fluid_solid_pairs<ExecSpace>("capsph::smooth_interfacial_viscosity",
                                 SmoothInterfacialViscosity<typename ExecSpace::memory_space>{
                                     s.x, s.y, s.vx, s.vy, s.mass, s.ax, s.ay, eta_, cutoff_,
                                     contact_.count, contact_.weight},
                                 ctx);
  }

 private:
  Real eta_, cutoff_;
  InterfacialContact contact_;
};

class InterfacialTerm final : public TermOnEveryBackend<InterfacialTerm> {
 public:
  InterfacialTerm(const std::string& table, bool enabled, bool smooth, Real eta, Real cutoff)
      : TermOnEveryBackend(table, enabled), smooth_(smooth), eta_(eta), cutoff_(cutoff) {}

  std::string describe() const override {
    return "form = " + toml_string(smooth_ ? "smooth" : "per_pair") + "\n" +
           "eta = " + toml_shortest_float(eta_) + "  # Pa s\n" +
           "cutoff = " + toml_shortest_float(cutoff_) + "  # m\n";
  }

  Real cutoff(const Scene&) const override { return cutoff_; }

  // dt <= 0.5 / k with the largest drag rate k = 2 eta* N / m, on a liquid particle of the
  // lightest material (core/time_step.hpp). N: per pair, a bound on the partners' count (the
  // lattice sites within L0^S of a point number at most pi (L0^S / L0 + 1/sqrt(2))^2); smooth,
  // the contact count N_c, which that form never exceeds.
  TermTimeStepLimit time_step_limit(const Scene& scene) const override {
    Real min_density = 1e300;
    for (const Material& m : scene.materials) min_density = std::fmin(min_density, m.density);
    const Real reach = cutoff_ / scene.spacing + 0.7071067811865476;
    const Real partners = smooth_ ? interfacial_contact(cutoff_ / scene.spacing).count
                                  : 3.14159265358979323846 * reach * reach;
    const Real mass = min_density * scene.spacing * scene.spacing;
    const Real rate = 2 * eta_ * partners / mass;
    return {rate > 0 ? 0.5 / rate : 0, "interfacial drag of [" + table() + "] (0.5 m/(2 eta* N))"};
  }

  template <class ExecSpace>
  void append(TermStages<ExecSpace>& stages, const Scene& scene) const {
    if (smooth_)
      stages.push_back(std::make_unique<SmoothStage<ExecSpace>>(
          eta_, cutoff_, interfacial_contact(cutoff_ / scene.spacing)));
    else if (pair_sums_in_float(scene.precision))
      stages.push_back(std::make_unique<PerPairStage<ExecSpace, float>>(eta_, cutoff_));
    else
      stages.push_back(std::make_unique<PerPairStage<ExecSpace, double>>(eta_, cutoff_));
  }

 private:
  bool smooth_;
  Real eta_, cutoff_;
};

}  // namespace

std::shared_ptr<const PhysicsTerm> read_interfacial_viscosity_term(const detail::Table& top,
                                                                   const std::string& table,
                                                                   const Scene& scene);

std::shared_ptr<const PhysicsTerm> read_interfacial_viscosity_term(const detail::Table& top,
                                                                   const std::string& table,
                                                                   const Scene&) {
  const detail::Table t = top.table(table, "[" + table + "]", {"enabled", "form", "eta", "cutoff"});
  if (!t.present()) return nullptr;
  const bool enabled = t.boolean("enabled", true);
  const bool smooth = t.choice("form", {"per_pair", "smooth"}, "per_pair") == "smooth";
  const Real eta = t.real("eta", detail::Range::non_negative(), "Pa s");
  const Real cutoff = t.real("cutoff", detail::Range::positive(), "m");
  return std::make_shared<InterfacialTerm>(table, enabled, smooth, eta, cutoff);
}

}  // namespace capsph
