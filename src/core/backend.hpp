#pragma once
// Names of the Kokkos backends capsph is built for, and which one runs.
#include <string>
#include <vector>

namespace capsph {

enum class Backend { serial, openmp, cuda };

// Backends compiled into this build, in order of preference (the first is the default): cuda,
// then openmp, then serial, as far as Kokkos has them.
std::vector<Backend> available_backends();
std::string backend_name(Backend backend);
// Parses "serial", "openmp" or "cuda"; throws std::invalid_argument naming the ones this build
// has.
Backend parse_backend(const std::string& name);
// The build's backends as one line, e.g. "openmp, serial".
std::string available_backends_text();

}  // namespace capsph
