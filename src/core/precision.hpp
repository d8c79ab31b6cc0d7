#pragma once
// Floating-point precision of a run (scene key discretisation.precision, docs/solver.md):
//   double: every value and every operation in double;
//   mixed:  the state (positions, velocities, densities) and the integration stay double; the
//           pair sums (density, fluid and capillary forces) compute in float from separations
//           taken in double, so a position keeps its 1e-16 relative resolution;
//   float:  the pair sums as in mixed, and the state rounded to float at every step, as a
//           float code stores it (the Views stay double: the memory is that of double).
#include <stdexcept>
#include <string>

namespace capsph {

enum class Precision { double_, mixed, float_ };

inline Precision parse_precision(const std::string& name) {
  if (name == "double") return Precision::double_;
  if (name == "mixed") return Precision::mixed;
  if (name == "float") return Precision::float_;
  throw std::invalid_argument("unknown precision '" + name + "' (expected double, mixed or float)");
}

inline const char* precision_name(Precision p) {
  switch (p) {
    case Precision::double_:
      return "double";
    case Precision::mixed:
      return "mixed";
    case Precision::float_:
      return "float";
  }
  return "?";
}

// The pair sums compute in float unless the run is in double.
inline bool pair_sums_in_float(Precision p) { return p != Precision::double_; }

}  // namespace capsph
