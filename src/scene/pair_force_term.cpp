// The pairwise inter-particle force as a self-owned term (docs/method.md section 3,
// docs/capillary.md): the [pair_force] table and its strengths (given as s, as a surface tension
// or as a contact angle to calibrate), their description, the cut-off h_p, the capillary
// time-step limit and the stage on every backend and in both pair arithmetics, between fluid
// pairs and between a fluid particle and its solid partners (kernels/forces/cohesion_pairs.hpp).
// The registry lists it first, so its stage runs right after the built-in ones.
#include "core/toml_text.hpp"
#include "forces/cohesion_pairs.hpp"
#include "scene/pair_force_continuum.hpp"
#include "scene/pair_force_shape.hpp"
#include "scene/physics_term.hpp"
#include "scene/scene_toml.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

namespace capsph {

namespace {

using detail::format_real;
using detail::locate;
using detail::quoted_list;
using detail::Range;
using detail::Table;

constexpr const char* pair_force_table = "pair_force";  // its registry name

template <class ExecSpace, class Shape, class S>
class PairForceStage final : public ForceStage<ExecSpace> {
 public:
  using Space = typename ExecSpace::memory_space;

  PairForceStage(const Shape& shape, const std::vector<Real>& strength, int num_materials)
      : shape_(shape), strength_(on_device(strength)), n_(num_materials) {}

  void run(const StageContext<ExecSpace>& ctx) const override {
    auto& s = ctx.state;
    const CohesionPairs<Shape, Space, S> pairs{{s.ax, s.ay}, shape_, strength_, n_,
                                               ctx.partners, s.x,    s.y};
    fluid_pairs<ExecSpace>("capsph::pair_force", pairs, ctx);
    fluid_solid_pairs<ExecSpace>("capsph::pair_force_walls", pairs, ctx);
  }

 private:
  static Kokkos::View<const Real*, Space> on_device(const std::vector<Real>& host) {
    Kokkos::View<Real*, Space> v("capsph::pair_strength", host.size());
    Kokkos::deep_copy(v, Kokkos::View<const Real*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>(
                             host.data(), host.size()));
    return v;
  }

  Shape shape_;
  Kokkos::View<const Real*, Space> strength_;  // s_ab, num_materials^2
  int n_;
};

class PairForceTerm final : public TermOnEveryBackend<PairForceTerm> {
 public:
  // materials: the scene's material names, for the description's strength entries.
  PairForceTerm(const std::string& table, bool enabled, PairForce pf,
                std::vector<std::string> materials)
      : TermOnEveryBackend(table, enabled), pf_(std::move(pf)), materials_(std::move(materials)) {}

  const PairForce& parameters() const { return pf_; }

  std::string describe() const override {
    std::string o =
        "shape = " + toml_string(pf_.shape == PairForceShape::spline ? "spline" : "cosine") + "\n" +
        "range = " + toml_shortest_float(pf_.range) + "  # m\n" +
        "spline = { repulsion = " + toml_shortest_float(pf_.spline_repulsion) +
        ", attraction = " + toml_shortest_float(pf_.spline_attraction) +
        ", ratio = " + toml_shortest_float(pf_.spline_ratio) + " }\n" +
        "calibration_ratio = " + toml_shortest_float(pf_.calibration_ratio) + "\n";
    const std::size_t n = materials_.size();
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a; b < n; ++b)
        if (a * n + b < pf_.strength.size() && pf_.strength[a * n + b] != 0)
          o += "[[" + table() + ".strength]]\n" + "a = " + toml_string(materials_[a]) + "\n" +
               "b = " + toml_string(materials_[b]) + "\n" +
               "s = " + toml_shortest_float(pf_.strength[a * n + b]) + "  # N/m\n";
    return o;
  }

  Real cutoff(const Scene&) const override { return pf_.range; }

  // The capillary limit with the continuum sigma of the strongest pair
  // (scene/pair_force_continuum.hpp).
  TermTimeStepLimit time_step_limit(const Scene& scene) const override {
    const Real sigma = strongest_continuum_surface_tension(pf_, scene.spacing);
    if (!(sigma > 0)) return {};
    return {capillary_time_step(scene, sigma), "capillary (0.25 sqrt(rho h^3/(2 pi sigma)))"};
  }

  template <class ExecSpace>
  void append(TermStages<ExecSpace>& stages, const Scene& scene) const {
    const int n = static_cast<int>(scene.materials.size());
    with_pair_force_shape(pf_, [&](const auto& shape) {
      using Shape = std::decay_t<decltype(shape)>;
      if (pair_sums_in_float(scene.precision))
        stages.push_back(
            std::make_unique<PairForceStage<ExecSpace, Shape, float>>(shape, pf_.strength, n));
      else
        stages.push_back(
            std::make_unique<PairForceStage<ExecSpace, Shape, double>>(shape, pf_.strength, n));
    });
  }

 private:
  PairForce pf_;
  std::vector<std::string> materials_;
};

std::vector<std::string> material_names(const Scene& scene) {
  std::vector<std::string> names;
  for (const Material& m : scene.materials) names.push_back(m.name);
  return names;
}

int material_named(const Table& t, const std::string& key, const Scene& scene) {
  const std::string name = t.string(key);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    if (scene.materials[i].name == name) return static_cast<int>(i);
    names.push_back(scene.materials[i].name);
  }
  t.fail(key,
         "unknown material '" + name + "'; the [[material]] tables define " + quoted_list(names));
}

// Reads the table's keys after `shape` (not "none") into pf.
void read_pair_force(const Table& t, const Scene& scene, PairForce& pf) {
  pf.range = t.real("range", Range::positive(), "m");
  const Table sp = t.table("spline", "[pair_force.spline]", {"repulsion", "attraction", "ratio"});
  // Defaults: the soft spline of docs/capillary.md (range 6 L0): its repulsion balances 80 % of
  // the attraction's virial, so the bulk stays liquid and the EOS carries the rest.
  pf.spline_repulsion = sp.real("repulsion", Range::positive(), "", 1.303);
  pf.spline_attraction = sp.real("attraction", Range::non_negative(), "", 1);
  pf.spline_ratio = sp.real("ratio", Range::half_open(0, 1), "", 0.85);

  const std::size_t n = scene.materials.size();
  pf.strength.assign(n * n, 0);
  std::vector<char> given(n * n, 0);
  // A liquid's strength with itself may be given as the surface tension it should produce:
  // s = sigma / (continuum sigma per unit strength x calibration_ratio), the ratio measured by
  // Laplace drops for this shape and resolution (docs/capillary.md; 1 = the continuum estimate).
  pf.calibration_ratio = t.real("calibration_ratio", Range::positive(), "", 1);
  const auto entries = t.tables("strength", "[[pair_force.strength]]",
                                {"a", "b", "s", "surface_tension", "contact_angle", "calibration"});
  if (entries.empty())
    t.fail("strength",
           "expected at least one entry {a = \"material\", b = \"material\", s = "
           "strength (N/m)}");
  std::vector<std::size_t> by_angle;  // resolved after the loop: s_aa may come later
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const Table& e = entries[k];
    const int a = material_named(e, "a", scene), b = material_named(e, "b", scene);
    const std::size_t ab = static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b);
    const std::size_t ba = static_cast<std::size_t>(b) * n + static_cast<std::size_t>(a);
    if (given[ab])
      e.fail("b", "the strength between '" + scene.materials[a].name + "' and '" +
                      scene.materials[b].name + "' is given twice");
    Real strength = 0;
    if (e.has("contact_angle")) {
      if (e.has("s") || e.has("surface_tension"))
        e.fail("contact_angle", "give one of s, surface_tension and contact_angle, not several");
      if (a == b)
        e.fail("contact_angle",
               "a contact angle sets the strength between a liquid (a) and a "
               "solid (b); give s or surface_tension for a material with itself");
      if (!e.has("calibration"))
        e.fail("contact_angle",
               "expected calibration = \"FILE\" (written by capsph calibrate "
               "--contact-angle) next to contact_angle");
      by_angle.push_back(k);
    } else if (e.has("calibration")) {
      e.fail("calibration", "only with contact_angle = DEGREES");
    } else if (e.has("surface_tension")) {
      if (e.has("s")) e.fail("s", "give either s (N/m) or surface_tension (N/m), not both");
      if (a != b)
        e.fail("surface_tension",
               "a surface tension sets a liquid's strength with itself; "
               "give s for a pair of different materials");
      const Real sigma = e.real("surface_tension", Range::positive(), "N/m");
      strength = strength_for_surface_tension(sigma, pf, scene.spacing, pf.calibration_ratio);
    } else {
      strength = e.real("s", Range::any(), "N/m");
    }
    pf.strength[ab] = pf.strength[ba] = strength;
    given[ab] = given[ba] = 1;
  }
  // A contact angle: s_ls from a sessile-drop calibration of this liquid (calibration/
  // calibration_theta.hpp), interpolated in cos theta between its measured ratios s_ls/s_ll.
  // The file is read by the calibration step (calibration/scene_calibration.hpp); until then
  // s_ls is NaN, which no run accepts.
  for (const std::size_t k : by_angle) {
    const Table& e = entries[k];
    const int a = material_named(e, "a", scene), b = material_named(e, "b", scene);
    const std::size_t aa = static_cast<std::size_t>(a) * n + static_cast<std::size_t>(a);
    const Real s_ll = pf.strength[aa];
    if (!given[aa] || !(s_ll > 0))
      e.fail("a", "a contact angle needs the strength of '" + scene.materials[a].name +
                      "' with itself (s or surface_tension), positive");
    ContactAngleStrength angle;
    angle.liquid = a;
    angle.solid = b;
    angle.degrees = e.real("contact_angle", Range::closed(0, 180), "degrees");
    std::filesystem::path file = e.string("calibration");
    if (file.is_relative()) file = std::filesystem::path(scene.file).parent_path() / file;
    angle.calibration = file.string();
    angle.angle_where = locate(e.context(), e.find("contact_angle"), e.key_path("contact_angle"),
                               &angle.angle_override);
    angle.calibration_where = locate(e.context(), e.find("calibration"), e.key_path("calibration"),
                                     &angle.calibration_override);
    pf.uncalibrated.push_back(angle);
    const std::size_t ab = static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b);
    const std::size_t ba = static_cast<std::size_t>(b) * n + static_cast<std::size_t>(a);
    pf.strength[ab] = pf.strength[ba] = std::numeric_limits<Real>::quiet_NaN();
  }
  if (pf.range > scene.domain.xmax - scene.domain.xmin)
    t.fail("range",
           "the pair-force range " + format_real(pf.range) + " m is larger than the domain");
}

}  // namespace

std::shared_ptr<const PhysicsTerm> read_pair_force_term(const Table& top, const std::string& table,
                                                        const Scene& scene);

std::shared_ptr<const PhysicsTerm> read_pair_force_term(const Table& top, const std::string& table,
                                                        const Scene& scene) {
  const Table t = top.table(table, "[" + table + "]",
                            {"shape", "range", "strength", "spline", "calibration_ratio"});
  if (!t.present()) return nullptr;
  PairForce pf;
  pf.where = t.where();
  const std::string shape = t.choice("shape", {"cosine", "spline", "none"}, "cosine");
  if (shape == "none")  // switched off: nothing of it runs (Scene::switched_off_terms)
    return std::make_shared<PairForceTerm>(table, false, pf, material_names(scene));
  pf.shape = shape == "spline" ? PairForceShape::spline : PairForceShape::cosine;
  read_pair_force(t, scene, pf);
  return std::make_shared<PairForceTerm>(table, true, std::move(pf), material_names(scene));
}

const PairForce* pair_force_of(const Scene& scene) {
  const auto* term = dynamic_cast<const PairForceTerm*>(scene.term(pair_force_table));
  return term ? &term->parameters() : nullptr;
}

void set_pair_force(Scene& scene, PairForce pair_force) {
  auto term = std::make_shared<PairForceTerm>(pair_force_table, true, std::move(pair_force),
                                              material_names(scene));
  for (auto& t : scene.terms)
    if (t->table() == pair_force_table) {
      t = std::move(term);
      return;
    }
  // First in the registry (scene/term_registry.cpp): its stage runs before the other terms'.
  scene.terms.insert(scene.terms.begin(), std::move(term));
  auto& off = scene.switched_off_terms;
  off.erase(std::remove(off.begin(), off.end(), pair_force_table), off.end());
}

}  // namespace capsph
