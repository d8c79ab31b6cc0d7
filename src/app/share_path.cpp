#include "app/share_path.hpp"

namespace capsph {

namespace fs = std::filesystem;

fs::path share_directory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  for (const fs::path& candidate : {exe.parent_path().parent_path() / "share" / "capsph",
                                    exe.parent_path() / "share" / "capsph"})
    if (fs::is_directory(candidate, ec)) return candidate;
  return {};
}

fs::path shared_file(const std::string& relative) {
  const fs::path dir = share_directory();
  std::error_code ec;
  if (dir.empty() || !fs::exists(dir / relative, ec)) return {};
  return dir / relative;
}

}  // namespace capsph
