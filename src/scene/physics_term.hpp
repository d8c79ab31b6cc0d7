#pragma once
// A physics term that owns itself (docs/solver.md, "Terms that own themselves"): one unit that
// reads and describes its own scene table, gives its cut-off and its time-step limit, and
// appends its stages to the force evaluation on every backend of the build. The scene holds the
// terms its tables asked for (Scene::terms); the registry (scene/term_registry.cpp) names them.
//
// The interface is host-side only: its virtual calls run once per run (set-up), never inside a
// kernel; a term's stages are ordinary ForceStages over plain Views
// (kernels/forces/force_stage.hpp).
#include "core/execution_spaces.hpp"
#include "scene/scene.hpp"
#include "forces/force_stage.hpp"

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace capsph {

template <class ExecSpace>
using TermStages = std::vector<std::unique_ptr<ForceStage<ExecSpace>>>;

// A limit on the time step (s) and its name in messages ("capillary wave, [csf] (...)").
struct TermTimeStepLimit {
  Real seconds = 0;  // 0: none
  std::string name;
};

// The capillary-wave limit dt <= 0.25 sqrt(rho h^3 / (2 pi sigma)) (docs/method.md section 1,
// docs/csf.md) with the scene's lightest material: the limit of every term that carries a
// surface tension sigma (N/m).
inline Real capillary_time_step(const Scene& scene, Real sigma) {
  Real rho = 1e300;
  for (const Material& m : scene.materials) rho = std::fmin(rho, m.density);
  const Real h = scene.smoothing_length();
  return 0.25 * std::sqrt(rho * h * h * h / (2 * M_PI * sigma));
}

class PhysicsTerm {
 public:
  // enabled false: the table is present with enabled = false, and nothing of the term runs
  // (the reader keeps it out of Scene::terms and names it in Scene::switched_off_terms).
  explicit PhysicsTerm(std::string table, bool enabled = true)
      : table_(std::move(table)), enabled_(enabled) {}
  virtual ~PhysicsTerm() = default;

  // The scene table the term was read from (its registry name), e.g. "csf".
  const std::string& table() const { return table_; }
  bool enabled() const { return enabled_; }

  // The table's keys as they ran, defaults included, as TOML lines that read back into the same
  // term (the header "[table]" is written by the scene description).
  virtual std::string describe() const = 0;
  // The largest distance its pair loops reach (m): the neighbour grid covers it.
  virtual Real cutoff(const Scene& scene) const = 0;
  virtual TermTimeStepLimit time_step_limit(const Scene& scene) const = 0;

  // Appends the term's stages for one backend; they run after the built-in stages, in the
  // registry's order.
#define CAPSPH_TERM_APPEND_STAGES(Space) \
  virtual void append_stages(TermStages<Space>& stages, const Scene& scene) const = 0;
  CAPSPH_FOR_EACH_EXECUTION_SPACE(CAPSPH_TERM_APPEND_STAGES)
#undef CAPSPH_TERM_APPEND_STAGES

 private:
  std::string table_;
  bool enabled_;
};

// The base a term derives from: it writes one member template
//   template <class ExecSpace> void append(TermStages<ExecSpace>&, const Scene&) const;
// and this forwards every backend's append_stages to it.
template <class Term>
class TermOnEveryBackend : public PhysicsTerm {
 public:
  using PhysicsTerm::PhysicsTerm;
#define CAPSPH_TERM_FORWARD_STAGES(Space)                                            \
  void append_stages(TermStages<Space>& stages, const Scene& scene) const override { \
    static_cast<const Term&>(*this).template append<Space>(stages, scene);           \
  }
  CAPSPH_FOR_EACH_EXECUTION_SPACE(CAPSPH_TERM_FORWARD_STAGES)
#undef CAPSPH_TERM_FORWARD_STAGES
};

}  // namespace capsph
