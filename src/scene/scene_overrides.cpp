#include "scene/scene_overrides.hpp"

#include "scene/utf8_check.hpp"

#include <cctype>
#include <sstream>

namespace capsph::detail {

namespace {

struct Segment {
  std::string name;
  long index = -1;  // [index] after the name, -1: none
};

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return {};
  const auto end = s.find_last_not_of(" \t");
  return s.substr(begin, end - begin + 1);
}

bool bare_key_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

class OverrideApplier {
 public:
  OverrideApplier(const ReadContext& ctx, std::string text) : ctx_(ctx), text_(std::move(text)) {}

  void apply(toml::value& root) {
    const auto eq = text_.find('=');
    if (eq == std::string::npos) error("", "expected key=value (e.g. time.end=0.5)");
    key_ = trim(text_.substr(0, eq));
    const std::string value_text = trim(text_.substr(eq + 1));
    if (key_.empty()) error("", "the key before '=' is empty");
    const std::vector<Segment> segments = split(key_);
    toml::value value = parse_value(value_text);
    place(root, segments, std::move(value));
  }

 private:
  [[noreturn]] void error(const std::string& key, const std::string& what) const {
    throw make_scene_error(SourceLocation{ctx_.file, 0, key}, what, text_);
  }

  std::string origin() const { return override_origin_prefix + text_; }

  // "a.b[2].c" -> {a}, {b, 2}, {c}
  std::vector<Segment> split(const std::string& key) const {
    std::vector<Segment> out;
    std::size_t i = 0;
    const char* syntax =
        "expected a dotted key such as time.end, material[0].viscosity or "
        "material.water.viscosity";
    while (true) {
      Segment s;
      while (i < key.size() && bare_key_char(key[i])) s.name += key[i++];
      if (s.name.empty()) error(key, syntax);
      if (i < key.size() && key[i] == '[') {
        const auto close = key.find(']', i);
        const std::string digits =
            close == std::string::npos ? std::string() : key.substr(i + 1, close - i - 1);
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
            digits.size() > 9)
          error(key, "expected a non-negative integer index in [] after '" + s.name + "'");
        s.index = std::stol(digits);
        i = close + 1;
      }
      out.push_back(s);
      if (i == key.size()) break;
      if (key[i] != '.') error(key, syntax);
      ++i;
    }
    return out;
  }

  toml::value parse_value(const std::string& value_text) const {
    const std::string name = origin();
    if (const std::string bad = describe_invalid_utf8(value_text); !bad.empty())
      error(key_, "the value is " + bad);
    try {
      std::istringstream in("v = " + value_text + "\n");
      const toml::value parsed = toml::parse(in, name);
      return parsed.at("v");
    } catch (const std::exception& e) {
      const bool bare_word = !value_text.empty() &&
                             std::isalpha(static_cast<unsigned char>(value_text[0])) &&
                             value_text.find_first_of("\"'[]{}=\\\n") == std::string::npos;
      if (!bare_word) {
        std::string reason = e.what();
        reason = reason.substr(0, reason.find('\n'));
        error(key_, "the value '" + value_text +
                        "' is not a TOML value (a number, true/false, \"string\", [array] or "
                        "{inline = table}): " +
                        reason);
      }
    }
    std::istringstream in("v = \"" + value_text + "\"\n");
    return toml::parse(in, name).at("v");
  }

  // An empty table carrying the override as its origin, for tables the override creates.
  toml::value new_table() const {
    std::istringstream in("v = {}\n");
    return toml::parse(in, origin()).at("v");
  }

  static bool is_array_of_tables(const toml::value& v) {
    if (!v.is_array() || v.as_array().empty()) return false;
    for (const auto& e : v.as_array())
      if (!e.is_table()) return false;
    return true;
  }

  static std::string element_names(const toml::value& array) {
    std::vector<std::string> names;
    for (const auto& e : array.as_array()) {
      const auto& t = e.as_table();
      const auto it = t.find("name");
      if (it != t.end() && it->second.is_string()) names.push_back(it->second.as_string().str);
    }
    return names.empty() ? std::string("none has a name") : "names: " + join(names);
  }

  toml::value& element(toml::value& array, long index, const std::string& path) const {
    const auto n = static_cast<long>(array.as_array().size());
    if (index >= n)
      error(key_, "index " + std::to_string(index) + " is out of range: '" + path + "' has " +
                      std::to_string(n) + " element" + (n == 1 ? "" : "s") +
                      " (indices start at 0; overrides cannot add elements)");
    return array.as_array()[static_cast<std::size_t>(index)];
  }

  void place(toml::value& root, const std::vector<Segment>& segments, toml::value value) const {
    toml::value* node = &root;
    std::string path;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const Segment& s = segments[k];
      const bool last = k + 1 == segments.size();
      if (!node->is_table())
        error(key_, "'" + path + "' is " + describe_value(*node) +
                        ", not a table, so it has no key '" + s.name + "'");
      auto& table = node->as_table();
      path += (path.empty() ? "" : ".") + s.name;
      auto it = table.find(s.name);

      if (s.index >= 0) {
        if (it == table.end() || !it->second.is_array())
          error(key_, "'" + path + "' is not an array in the scene, so it has no element [" +
                          std::to_string(s.index) + "]");
        toml::value& e = element(it->second, s.index, path);
        path += "[" + std::to_string(s.index) + "]";
        if (last) {
          e = std::move(value);
          return;
        }
        node = &e;
        continue;
      }
      if (last) {
        table[s.name] = std::move(value);
        return;
      }
      if (it == table.end()) {
        it = table.emplace(s.name, new_table()).first;
      } else if (is_array_of_tables(it->second)) {
        // material.water.viscosity: the next segment names the element.
        const Segment& pick = segments[++k];
        if (pick.index >= 0 || k + 1 == segments.size())
          error(key_, "'" + path + "' is an array of tables: select an element as " + path +
                          "[0].key or " + path + ".<name>.key");
        toml::value* found = nullptr;
        for (auto& e : it->second.as_array()) {
          const auto& t = e.as_table();
          const auto name = t.find("name");
          if (name != t.end() && name->second.is_string() &&
              name->second.as_string().str == pick.name)
            found = &e;
        }
        if (!found)
          error(key_, "no element of '" + path + "' is named '" + pick.name + "' (" +
                          element_names(it->second) + "; or select by index, " + path + "[0])");
        path += "." + pick.name;
        node = found;
        continue;
      }
      node = &it->second;
    }
  }

  const ReadContext& ctx_;
  std::string text_;
  std::string key_;
};

}  // namespace

void apply_overrides(toml::value& root, const std::vector<std::string>& overrides,
                     const ReadContext& ctx) {
  for (const auto& text : overrides) OverrideApplier(ctx, text).apply(root);
}

}  // namespace capsph::detail
