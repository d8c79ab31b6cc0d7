// The Monaghan-Kajtar (2009) repulsive boundary force as a self-owned term (docs/method.md §4,
// docs/walls.md): the [repulsive_wall] table, its description, its cut-off 2 h_w and its stage
// on every backend, gathered by the fluid particles over their solid partners
// (kernels/walls/repulsive_wall_pairs.hpp). With the repulsive wall model it is the only force
// that keeps the fluid out of the solids ([boundary] then requires it, scene/scene_boundary.cpp);
// with the others a guard against penetration at contact lines. No time-step limit of its own:
// its accelerations enter the force limit.
#include "core/toml_text.hpp"
#include "scene/physics_term.hpp"
#include "scene/scene_toml.hpp"
#include "walls/repulsive_wall_pairs.hpp"

#include <memory>

namespace capsph {

namespace {

template <class ExecSpace, class S>
class RepulsiveWallStage final : public ForceStage<ExecSpace> {
 public:
  RepulsiveWallStage(Real k_over_beta, Real h) : k_over_beta_(k_over_beta), h_(h) {}
  void run(const StageContext<ExecSpace>& ctx) const override {
    auto& s = ctx.state;
    fluid_solid_pairs<ExecSpace>("capsph::repulsive_wall",
                                 RepulsiveWallPairs<typename ExecSpace::memory_space, S>{
                                     {s.ax, s.ay}, k_over_beta_, h_, s.x, s.y, s.mass},
                                 ctx);
  }

 private:
  Real k_over_beta_, h_;
};

class RepulsiveWallTerm final : public TermOnEveryBackend<RepulsiveWallTerm> {
 public:
  // strength K (m^2/s^2); range h_w (m; 0: the kernel's h); spacing_ratio beta = fluid spacing
  // over boundary spacing.
  RepulsiveWallTerm(const std::string& table, bool enabled, Real strength, Real range,
                    Real spacing_ratio)
      : TermOnEveryBackend(table, enabled),
        strength_(strength),
        range_(range),
        spacing_ratio_(spacing_ratio) {}

  std::string describe() const override {
    return "strength = " + toml_shortest_float(strength_) + "  # m^2/s^2\n" +
           "range = " + toml_shortest_float(range_) + "  # m (0: the kernel's h)\n" +
           "spacing_ratio = " + toml_shortest_float(spacing_ratio_) + "\n";
  }

  Real cutoff(const Scene& scene) const override { return 2 * range(scene); }

  TermTimeStepLimit time_step_limit(const Scene&) const override { return {}; }

  template <class ExecSpace>
  void append(TermStages<ExecSpace>& stages, const Scene& scene) const {
    const Real k_over_beta = strength_ / spacing_ratio_;
    if (pair_sums_in_float(scene.precision))
      stages.push_back(
          std::make_unique<RepulsiveWallStage<ExecSpace, float>>(k_over_beta, range(scene)));
    else
      stages.push_back(
          std::make_unique<RepulsiveWallStage<ExecSpace, double>>(k_over_beta, range(scene)));
  }

 private:
  Real range(const Scene& scene) const { return range_ > 0 ? range_ : scene.smoothing_length(); }

  Real strength_, range_, spacing_ratio_;
};

}  // namespace

std::shared_ptr<const PhysicsTerm> read_repulsive_wall_term(const detail::Table& top,
                                                            const std::string& table,
                                                            const Scene& scene);

std::shared_ptr<const PhysicsTerm> read_repulsive_wall_term(const detail::Table& top,
                                                            const std::string& table,
                                                            const Scene&) {
  const detail::Table t =
      top.table(table, "[" + table + "]", {"enabled", "strength", "range", "spacing_ratio"});
  if (!t.present()) return nullptr;
  const bool enabled = t.boolean("enabled", true);
  const Real strength = t.real("strength", detail::Range::positive(), "m^2/s^2");
  const Real range = t.real("range", detail::Range::non_negative(), "m; 0 = the kernel's h", 0);
  const Real spacing_ratio = t.real("spacing_ratio", detail::Range::positive(), "", 1);
  return std::make_shared<RepulsiveWallTerm>(table, enabled, strength, range, spacing_ratio);
}

}  // namespace capsph
