// libFuzzer target for the scene reader (docs/reliability.md): any byte string given as a scene
// file must either parse into a Scene or be rejected with a SceneError that names the file;
// anything else (another exception, a crash, a sanitizer report, a hang) is a bug. Built by
// -DCAPSPH_ENABLE_FUZZING=ON with clang (tests/fuzz/CMakeLists.txt); run by scripts/fuzz.
#include "scene/scene_reader.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)capsph::parse_scene(text, "fuzz.toml");
  } catch (const capsph::SceneError& e) {
    if (std::string(e.what()).find("fuzz.toml") == std::string::npos) {
      std::fprintf(stderr, "a scene error that does not name the file: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
