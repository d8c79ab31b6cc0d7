#pragma once
// Files the program uses besides itself (the figure scripts, the cases, the measured
// speed-accuracy table), found relative to the running executable, never to the source tree:
// an install has PREFIX/bin/capsph and PREFIX/share/capsph/...; the build tree has BUILD/capsph
// and BUILD/share/capsph/... (links to the sources' scripts/, cases/ and data/, made by
// cmake/CapsphInstall.cmake). A program copied elsewhere without them finds none and says so.
#include <filesystem>
#include <string>

namespace capsph {

// The share directory next to the running executable (/proc/self/exe): the first of
// EXE_DIR/../share/capsph and EXE_DIR/share/capsph that exists; empty if neither does.
std::filesystem::path share_directory();

// share_directory() / relative; empty if there is no share directory or no such file.
std::filesystem::path shared_file(const std::string& relative);

}  // namespace capsph
