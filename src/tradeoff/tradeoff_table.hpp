#pragma once
// The measured speed-accuracy table (data/tradeoff_table.toml, docs/tradeoff.md): for each
// reference problem, its reference value, the physics its measurements were made with (the
// scene, the --set values of its default setting and the resolved parameters that run
// recorded, the program and its physics revision) and, for each measured setting, the value,
// the error against the reference, the CPU time and the --set values that make it. Written by
// scripts/tradeoff --update-table; read by `capsph choose`.
#include <filesystem>
#include <string>
#include <vector>

namespace capsph {

struct TradeoffSetting {
  std::string label;   // "default", "safety=2", "L0=37.5um"
  std::string knob;    // "default" or the one knob changed
  std::string status;  // "ok", "not steady", "fit warning", "bad input: ...", ...
  // NaN where the setting has no such figure (not measured, no scatter).
  double measured, scatter, error_abs, error_rel, change_rel, cpu_s;
  // Near the reference only by moving further than the default's error (not converged).
  bool compensation = false;
  std::vector<std::string> set;  // --set values in place of the default's
};

struct TradeoffProblem {
  std::string name, title, quantity, unit;
  double reference = 0;
  std::string reference_source;  // "known", or the label of the setting that defines it
  std::string reference_text;
  std::string scene;                   // path, resolved against the table file's directory
  std::vector<std::string> overrides;  // the default setting's --set values
  std::string model;                   // resolved parameters its default run recorded
  std::string code_version, git_description, build;
  int physics_revision = 0;  // 0: not recorded
  std::vector<TradeoffSetting> settings;

  bool is_angle() const { return unit == "deg"; }
  // The "default" setting (the table is refused without one).
  const TradeoffSetting& default_setting() const;
};

struct TradeoffTable {
  std::string file;
  int format_version = 0;
  std::string written, sweep, source, cost;
  std::vector<std::string> choosable_status;  // statuses a chosen setting may have
  std::vector<TradeoffProblem> problems;

  const TradeoffProblem* find(const std::string& name) const;  // null if there is none
};

inline constexpr int tradeoff_table_format_version = 1;

// Reads and checks the table. Throws SceneError naming the file, the line and the key for
// anything malformed (an unknown key, a missing one, a wrong type, no default setting).
TradeoffTable read_tradeoff_table(const std::filesystem::path& path);

}  // namespace capsph
