// The compiler and flags capsph was built with (src/CMakeLists.txt passes them in): results can
// differ in the last bits between instruction sets, so every output records them.
#include "core/version.hpp"

#ifndef CAPSPH_BUILD_DESCRIPTION
#define CAPSPH_BUILD_DESCRIPTION "unknown"
#endif

namespace capsph {
const char* build_description() { return CAPSPH_BUILD_DESCRIPTION; }
}  // namespace capsph
