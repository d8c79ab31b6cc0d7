#include "app/choose_command.hpp"

#include "app/share_path.hpp"
#include "core/physics_revision.hpp"
#include "output/run_info.hpp"
#include "tradeoff/tradeoff_choice.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <vector>

namespace capsph {

namespace {

constexpr const char* default_table = "data/tradeoff_table.toml";  // in the share directory

std::string figure(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

std::string percent(double v) { return std::isfinite(v) ? figure(100 * v, 2) + " %" : "-"; }

// "error 0.31 % (0.21 deg)": relative, and absolute in the problem's unit.
std::string error_text(const TradeoffProblem& p, const TradeoffSetting& s) {
  return "error " + percent(s.error_rel) + " (" + figure(s.error_abs, 2) + " " + p.unit + ")";
}

std::string cost_text(const TradeoffProblem& p, const TradeoffSetting& s) {
  const TradeoffSetting& d = p.default_setting();
  return figure(s.cpu_s) + " CPU s, " + figure(s.cpu_s / d.cpu_s, 2) + "x the default's " +
         figure(d.cpu_s) + " CPU s";
}

std::string bound_text(const TradeoffProblem& p, const ErrorTarget& t) {
  if (t.degrees) return figure(t.value) + " deg";
  return figure(100 * t.value) + " % (" + figure(t.value * std::fabs(p.reference)) + " " + p.unit +
         ")";
}

void print_setting(const TradeoffProblem& p, const TradeoffSetting& s, std::ostream& out) {
  out << "  " << s.label << ": " << error_text(p, s) << ", " << cost_text(p, s) << "\n";
  if (s.knob == "default") {
    out << "    the cases' default: nothing to change\n";
    return;
  }
  // As a shell would take them back (a strength table has spaces and braces).
  std::vector<const char*> words;
  for (const std::string& o : s.set) words.insert(words.end(), {"--set", o.c_str()});
  out << "    apply with: " << command_line_string(static_cast<int>(words.size()), words.data())
      << "\n";
}

}  // namespace

int choose_command(const ChooseArguments& args, std::ostream& out, std::ostream& err) {
  const std::filesystem::path path =
      args.table.empty() ? shared_file(default_table) : std::filesystem::path(args.table);
  if (path.empty())
    throw std::invalid_argument(std::string("no measured table: ") + default_table +
                                " is not next to the program (share directory '" +
                                share_directory().string() + "'); give one with --table FILE");
  const TradeoffTable table = read_tradeoff_table(path);
  if (args.list) {
    out << "measured problems in " << table.file << ":\n";
    for (const TradeoffProblem& p : table.problems)
      out << "  " << p.name << ": " << p.title << " (" << p.unit << "); the default's "
          << error_text(p, p.default_setting()) << "\n";
    return 0;
  }
  const TradeoffProblem* problem = table.find(args.quantity);
  if (!problem) {
    std::string known;
    for (const TradeoffProblem& p : table.problems) known += (known.empty() ? "" : ", ") + p.name;
    throw std::invalid_argument("unknown quantity '" + args.quantity + "': the table " +
                                table.file + " measures " + known);
  }
  const TradeoffProblem& p = *problem;
  const ErrorTarget target = parse_error_target(args.error);
  const SettingChoice c = choose_setting(p, table.choosable_status, target);

  for (const std::string& reason : staleness(p, physics_revision))
    err << "capsph choose: warning: the table may be stale for " << p.name << ": " << reason
        << ". Re-measure with scripts/tradeoff --update-table (docs/tradeoff.md).\n";

  out << p.name << ": " << p.title << "\n"
      << "  reference " << figure(p.reference, 6) << " " << p.unit << " (" << p.reference_source
      << "); measured with capsph " << p.code_version << " (" << p.git_description
      << "), physics revision " << p.physics_revision << "\n"
      << "  wall model: " << wall_model(p) << "\n"
      << "  wanted: error at most " << bound_text(p, target) << "; " << c.candidates
      << " measured settings, one knob at a time (" << table.file << ")\n"
      << "  a setting's --set values change the measured default run: " << p.scene << " with "
      << "the table's " << p.overrides.size() << " overrides\n";
  if (!c.chosen) {
    out << "no measured setting meets " << bound_text(p, target) << ".\n";
    if (c.most_accurate) {
      out << "the most accurate measured:\n";
      print_setting(p, *c.most_accurate, out);
    }
    out << "Settings beyond the table (finer L0, knobs combined) are not measured; "
           "docs/tradeoff.md says how to add them.\n";
    return 1;
  }
  out << "cheapest setting that meets it:\n";
  print_setting(p, *c.chosen, out);
  // The angle's own scatter near the reference (the reference setting's, else the default's).
  double scatter = p.default_setting().scatter;
  for (const TradeoffSetting& s : p.settings)
    if (s.label == p.reference_source && std::isfinite(s.scatter)) scatter = s.scatter;
  if (p.is_angle() && std::isfinite(scatter) &&
      (target.degrees ? target.value : target.value * std::fabs(p.reference)) < 2 * scatter)
    out << "  note: the bound is below twice the angle's own scatter (" + figure(scatter, 2) +
               " deg): the measurement cannot tell settings apart at this level\n";
  if (c.chosen->compensation) {
    out << "  note: it is near the reference by compensation (it moves the answer further from "
           "the default than the default's own error), not shown to be converged";
    if (c.without_compensation) {
      out << "; the cheapest without compensation:\n";
      print_setting(p, *c.without_compensation, out);
    } else {
      out << "; no setting meets the bound without it\n";
    }
  }
  return 0;
}

}  // namespace capsph
