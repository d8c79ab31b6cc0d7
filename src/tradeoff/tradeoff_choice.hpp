#pragma once
// Choosing from the measured speed-accuracy table (`capsph choose`, docs/tradeoff.md): the
// cheapest measured setting whose error against the problem's reference meets a bound, and
// whether the table is older than the physics it describes.
#include "tradeoff/tradeoff_table.hpp"

#include <string>
#include <vector>

namespace capsph {

// An error bound: relative ("1%", "0.01") or, for angles, in degrees ("0.5deg").
struct ErrorTarget {
  double value = 0;
  bool degrees = false;
  std::string text;  // as given
};
// Throws std::invalid_argument naming the text unless it is a positive number with an optional
// "%" or "deg" suffix.
ErrorTarget parse_error_target(const std::string& text);

// The setting's error in the target's units (relative, or degrees); NaN if not measured.
double error_in(const TradeoffSetting& s, const ErrorTarget& target);

struct SettingChoice {
  const TradeoffSetting* chosen = nullptr;  // the cheapest meeting the target; null: none
  const TradeoffSetting* without_compensation = nullptr;  // if chosen is a compensation: the
                                                          // cheapest that is not (null: none)
  const TradeoffSetting* most_accurate = nullptr;         // the smallest error of the candidates
  std::size_t candidates = 0;                             // settings with a measured error and cost
};

// Candidates: settings with a choosable status, a finite error and a positive CPU time, except
// the setting that defines a converged reference (its error is 0 by definition, not measured).
// Throws std::invalid_argument when degrees are asked for a quantity that is not an angle.
SettingChoice choose_setting(const TradeoffProblem& problem,
                             const std::vector<std::string>& choosable_status,
                             const ErrorTarget& target);

// Why the problem's measurements may no longer describe this capsph (empty: they do):
// - the table's physics revision differs from `physics_revision` (core/physics_revision.hpp),
//   or the table does not record one;
// - the problem's scene with its recorded overrides resolves, in this capsph, to other physics
//   than the table's model (the resolved parameters outside [scene] and [output]: the wall
//   model, forces, kernel, materials, geometry), or no longer reads.
std::vector<std::string> staleness(const TradeoffProblem& problem, int physics_revision);

// The wall model a problem was measured with, from its recorded model: [boundary] (the wall
// treatment, docs/walls.md) and the tables whose name says wall or interfacial (a repulsive
// wall, an interfacial viscosity), not the walls' geometry ([[wall]]), as
// "[boundary] model = ...; [repulsive_wall] strength = 3.0, range = ..."; "none" when there
// are none.
std::string wall_model(const TradeoffProblem& problem);

}  // namespace capsph
