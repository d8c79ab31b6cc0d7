#include "scene/scene_capillary.hpp"

#include "scene/pair_force_continuum.hpp"

#include <filesystem>
#include <limits>

namespace capsph::detail {

namespace {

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

void read_pair_force(const Table& top, Scene& scene) {
  const Table t = top.table("pair_force", "[pair_force]",
                            {"shape", "range", "strength", "spline", "calibration_ratio"});
  if (!t.present()) return;
  PairForce& pf = scene.pair_force;
  pf.where = t.where();
  const std::string shape = t.choice("shape", {"cosine", "spline", "none"}, "cosine");
  pf.shape = shape == "cosine"   ? PairForceShape::cosine
             : shape == "spline" ? PairForceShape::spline
                                 : PairForceShape::none;
  if (pf.shape == PairForceShape::none) return;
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

void read_capillary(const Table& top, Scene& scene) { read_pair_force(top, scene); }

}  // namespace capsph::detail
