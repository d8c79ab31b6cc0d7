#include "core/backend.hpp"

#include <Kokkos_Core.hpp>

#include <stdexcept>

namespace capsph {

std::vector<Backend> available_backends() {
  std::vector<Backend> backends;
#ifdef KOKKOS_ENABLE_CUDA
  backends.push_back(Backend::cuda);
#endif
#ifdef KOKKOS_ENABLE_OPENMP
  backends.push_back(Backend::openmp);
#endif
#ifdef KOKKOS_ENABLE_SERIAL
  backends.push_back(Backend::serial);
#endif
  return backends;
}

std::string backend_name(Backend backend) {
  switch (backend) {
    case Backend::serial:
      return "serial";
    case Backend::openmp:
      return "openmp";
    case Backend::cuda:
      return "cuda";
  }
  return "?";
}

std::string available_backends_text() {
  std::string text;
  for (Backend b : available_backends()) text += (text.empty() ? "" : ", ") + backend_name(b);
  return text;
}

Backend parse_backend(const std::string& name) {
  for (Backend b : available_backends())
    if (backend_name(b) == name) return b;
  throw std::invalid_argument("unknown backend '" + name +
                              "' (this build has: " + available_backends_text() + ")");
}

}  // namespace capsph
