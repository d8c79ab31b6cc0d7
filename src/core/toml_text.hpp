#pragma once
// TOML text for values that must read back exactly: the scene description (run.toml's
// effective parameters), the run record and the study's files all write through these.
#include <string>

namespace capsph {

// `text` as a TOML basic string, quotes included. With multiline, a """-delimited string that
// keeps newlines literal (readable scene text); otherwise a one-line "..." string.
std::string toml_string(const std::string& text, bool multiline = false);

// A TOML float that reads back bit for bit (%.17g, with ".0" added to integral values).
std::string toml_float(double value);

// The shortest TOML float that reads back bit for bit (".0" added to integral values): the
// scene description's numbers, as a user would write them.
std::string toml_shortest_float(double value);

}  // namespace capsph
