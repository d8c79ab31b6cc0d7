#pragma once
// The code version recorded in every output (generated at build time, cmake/CapsphVersion.cmake).
namespace capsph {
const char* version_string();     // project version, e.g. "0.1.0"
const char* git_description();    // `git describe --always --dirty`, or "unknown"
const char* build_description();  // compiler, build type and architecture flags
}  // namespace capsph
