#pragma once
// `capsph choose QUANTITY --error E`: the cheapest measured setting that meets an error bound on
// one of the reference problems, from the measured speed-accuracy table (docs/tradeoff.md).
#include <iosfwd>
#include <string>

namespace capsph {

struct ChooseArguments {
  std::string quantity;  // a problem of the table: laplace_sigma, sessile_theta, ...
  std::string error;     // "1%", "0.01", "0.5deg"
  std::string table;     // default: data/tradeoff_table.toml next to the program
  bool list = false;     // list the problems and their defaults' errors instead
};

// Exit codes: 0 a setting meets the bound (or --list); 1 no measured setting meets it (the
// message names the most accurate one); 2 bad input (unknown quantity, malformed bound or table;
// thrown as SceneError / std::invalid_argument). A stale table is a warning on `err`, the answer
// still printed on `out`.
int choose_command(const ChooseArguments& args, std::ostream& out, std::ostream& err);

}  // namespace capsph
