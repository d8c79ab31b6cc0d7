#include "scene/utf8_check.hpp"

#include <cstdio>

namespace capsph {

std::size_t first_invalid_utf8(const std::string& text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = byte(i);
    std::size_t length = 0;
    unsigned long code = 0, least = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      length = 2, code = c & 0x1F, least = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      length = 3, code = c & 0x0F, least = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      length = 4, code = c & 0x07, least = 0x10000;
    } else {
      return i;
    }
    if (i + length > n) return i;
    for (std::size_t k = 1; k < length; ++k) {
      if ((byte(i + k) & 0xC0) != 0x80) return i;
      code = (code << 6) | (byte(i + k) & 0x3F);
    }
    if (code < least || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return i;
    i += length;
  }
  return std::string::npos;
}

std::string describe_invalid_utf8(const std::string& text) {
  const std::size_t at = first_invalid_utf8(text);
  if (at == std::string::npos) return {};
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  char buf[128];
  std::snprintf(buf, sizeof buf,
                "not valid UTF-8: byte 0x%02X at line %zu, column %zu; TOML files must be UTF-8",
                static_cast<unsigned>(static_cast<unsigned char>(text[at])), line, column);
  return buf;
}

}  // namespace capsph
