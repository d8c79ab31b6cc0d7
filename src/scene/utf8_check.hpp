#pragma once
// TOML files must be UTF-8, and the toml11 parser reads past the end of its buffer on a literal
// string holding an invalid byte (found by tests/fuzz/fuzz_scene_reader.cpp): every text is
// checked here before toml11 sees it.
#include <cstddef>
#include <string>

namespace capsph {

// Byte offset of the first byte that does not start or continue a valid UTF-8 sequence
// (overlong forms, surrogates and code points above U+10FFFF are invalid), or npos.
std::size_t first_invalid_utf8(const std::string& text);

// "not valid UTF-8: byte 0x93 at line 12, column 9; TOML files must be UTF-8", or empty.
std::string describe_invalid_utf8(const std::string& text);

}  // namespace capsph
