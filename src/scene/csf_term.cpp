// The continuum surface force as a self-owned term (docs/csf.md): the [csf] table, its
// description, its cut-off (the kernel support), the capillary-wave time-step limit and its
// force stage on every backend and in both pair arithmetics. The stage runs the passes of
// kernels/forces/csf_pairs.hpp: the colour gradient over the fluid pairs, its smoothing, the
// unit normals, the curvature over the pairs that have normals, then the acceleration; its
// per-particle cache (CsfField) is its own, sized at the first evaluation and refilled at every
// one.
#include "forces/csf_pairs.hpp"
#include "scene/pair_force.hpp"
#include "smoothing/smoothing_kernel.hpp"
#include "scene/scene_toml.hpp"
#include "scene/physics_term.hpp"

#include <cmath>
#include <memory>

namespace capsph {

namespace {

using detail::format_real;

template <class ExecSpace, class S>
class CsfStage final : public ForceStage<ExecSpace> {
 public:
  using Space = typename ExecSpace::memory_space;

  // sigma (N/m); normal_threshold: the smallest |n| h with a normal (docs/csf.md).
  CsfStage(const GaussianKernel& kernel, Real sigma, Real normal_threshold)
      : kernel_(kernel), sigma_(sigma), threshold_over_h_(normal_threshold / kernel.h) {}

  void run(const StageContext<ExecSpace>& ctx) const override {
    using Kernel = GaussianKernel;
    auto& s = ctx.state;
    if (field_.size() != s.size()) field_ = allocate_csf_field<Space>(s.size());
    const Kokkos::RangePolicy<ExecSpace> fluid(0, ctx.n_fluid);
    Kokkos::parallel_for("capsph::csf_start", fluid,
                         CsfStart<Space>{field_, s.mass, s.material, ctx.materials});
    fluid_pairs<ExecSpace>("capsph::csf_colour_gradient",
                           ColourGradientPairs<Kernel, Space, S>{kernel_, s.x, s.y, field_}, ctx);
    const Real w0 = kernel_.value_sq(Real(0));
    Kokkos::parallel_for("capsph::csf_smoothing_start", fluid,
                         CsfSmoothingStart<Space>{field_, w0});
    fluid_pairs<ExecSpace>("capsph::csf_smoothed_gradient",
                           GradientSmoothingPairs<Kernel, Space, S>{kernel_, s.x, s.y, field_},
                           ctx);
    Kokkos::parallel_for("capsph::csf_unit_normal", fluid,
                         CsfUnitNormal<Space>{field_, threshold_over_h_, w0});
    fluid_pairs<ExecSpace>("capsph::csf_curvature",
                           CurvaturePairs<Kernel, Space, S>{kernel_, s.x, s.y, field_}, ctx);
    Kokkos::parallel_for("capsph::csf_force", fluid,
                         CsfAcceleration<Space>{field_, s.mass, s.ax, s.ay, sigma_, kernel_.h});
  }

 private:
  GaussianKernel kernel_;
  Real sigma_, threshold_over_h_;
  mutable CsfField<Space> field_;
};

// The smallest |n| h at which a particle has a normal: a flat surface's |n| h falls from 0.56 at
// the edge to 0.02 at 1.8 h inside, which keeps 99 % of the colour jump (docs/csf.md).
constexpr Real default_normal_threshold = 0.02;

class CsfTerm final : public TermOnEveryBackend<CsfTerm> {
 public:
  CsfTerm(const std::string& table, Real sigma, Real normal_threshold)
      : TermOnEveryBackend(table), sigma_(sigma), threshold_(normal_threshold) {}

  std::string describe() const override {
    return "surface_tension = " + format_real(sigma_) + "  # N/m\n" +
           "normal_threshold = " + format_real(threshold_) + "  # smallest |n| h with a normal\n";
  }

  Real cutoff(const Scene& scene) const override {
    return smoothing_support_factor(scene.kernel) * scene.smoothing_length();
  }

  // The capillary-wave limit dt <= 0.25 sqrt(rho h^3 / (2 pi sigma)) (Brackbill et al. 1992;
  // docs/csf.md) with the lightest liquid.
  TermTimeStepLimit time_step_limit(const Scene& scene) const override {
    return {capillary_time_step(scene, sigma_),
            "capillary wave of [" + table() + "] (0.25 sqrt(rho h^3/(2 pi sigma)))"};
  }

  template <class ExecSpace>
  void append(TermStages<ExecSpace>& stages, const Scene& scene) const {
    const GaussianKernel kernel(scene.smoothing_length());
    if (pair_sums_in_float(scene.precision))
      stages.push_back(std::make_unique<CsfStage<ExecSpace, float>>(kernel, sigma_, threshold_));
    else
      stages.push_back(std::make_unique<CsfStage<ExecSpace, double>>(kernel, sigma_, threshold_));
  }

 private:
  Real sigma_, threshold_;
};

}  // namespace

std::shared_ptr<const PhysicsTerm> read_csf_term(const detail::Table& top, const std::string& table,
                                                 const Scene& scene);

std::shared_ptr<const PhysicsTerm> read_csf_term(const detail::Table& top, const std::string& table,
                                                 const Scene& scene) {
  const detail::Table t =
      top.table(table, "[" + table + "]", {"surface_tension", "normal_threshold"});
  if (!t.present()) return nullptr;
  const Real sigma = t.real("surface_tension", detail::Range::positive(), "N/m");
  const Real threshold =
      t.real("normal_threshold", detail::Range::half_open(0, 0.5), "", default_normal_threshold);
  if (scene.kernel != SmoothingKernelKind::gaussian)
    t.fail_here("[" + table + "] needs discretisation.kernel = \"gaussian\" (the scene has \"" +
                smoothing_kernel_name(scene.kernel) +
                "\"): its curvature is carried to the edge along the Gaussian's surface profile "
                "(docs/csf.md)");
  if (const PairForce* pf = pair_force_of(scene))
    t.fail_here("[" + table +
                "] is an alternative to the pair force, and the scene has both "
                "([pair_force] at line " +
                std::to_string(pf->where.line) +
                "): the surface tension would be counted twice; remove one");
  // The colour field does not see solids, so the contact angle at a wall would be whatever the
  // truncated colour gives (docs/csf.md): refused rather than run uncontrolled.
  for (const Block& b : scene.blocks)
    if (b.kind == ParticleKind::solid)
      t.fail_here("[" + table + "] is for free liquid only: the scene has the solid [[block]] '" +
                  b.name + "' (line " + std::to_string(b.where.line) +
                  "), and CSF does not model a contact angle; use the pair force near walls");
  for (const Wall& w : scene.walls)
    t.fail_here("[" + table + "] is for free liquid only: the scene has the [[wall]] '" + w.name +
                "' (line " + std::to_string(w.where.line) +
                "), and CSF does not model a contact angle; use the pair force near walls");
  return std::make_shared<CsfTerm>(table, sigma, threshold);
}

}  // namespace capsph
