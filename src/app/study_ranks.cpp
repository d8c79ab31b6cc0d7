#include "app/study_ranks.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#ifdef CAPSPH_HAVE_MPI
// The C API only: Open MPI's and MPICH's deprecated C++ bindings would need their C++ library.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace capsph {

namespace {

// The process count an MPI launcher announces (0: not launched by one). Open MPI's mpirun sets
// OMPI_COMM_WORLD_SIZE, MPICH's hydra and Slurm's PMI set PMI_SIZE, PMIx launchers (srun
// --mpi=pmix) set PMIX_RANK with Slurm's SLURM_NTASKS beside it.
int launched_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::max(1, std::atoi(v));
  if (std::getenv("PMIX_RANK") || std::getenv("PMI_RANK")) {
    const char* tasks = std::getenv("SLURM_NTASKS");
    return tasks ? std::max(1, std::atoi(tasks)) : 2;  // unknown: assume several
  }
  return 0;
}

std::string host_name() {
  char name[256] = "";
  if (gethostname(name, sizeof name - 1) != 0) return "?";
  return name;
}

#ifdef CAPSPH_HAVE_MPI
// Waits for a non-blocking operation by testing it every few milliseconds: a blocking MPI call
// would spin a core at 100 % for as long as the other ranks run (rank 0's relaxation, the last
// runs), taking it from the runs.
void wait_politely(MPI_Request& request) {
  int done = 0;
  while (MPI_Test(&request, &done, MPI_STATUS_IGNORE), !done)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
}
#endif

}  // namespace

StudyRanks::StudyRanks() : host_(host_name()) {
  const int launched = launched_size();
#ifdef CAPSPH_HAVE_MPI
  if (launched == 0) return;
  int argc = 0;
  char** argv = nullptr;
  MPI_Init(&argc, &argv);
  joined_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  if (launched > 1)
    throw std::invalid_argument(
        "this capsph was built without MPI, but an MPI launcher started " +
        std::to_string(launched) +
        " processes: each would run the whole study into the same "
        "directory. Run `capsph study` once, or rebuild with MPI (scripts/setup installs "
        "OpenMPI; CMake's CAPSPH_ENABLE_MPI)");
#endif
}

StudyRanks::~StudyRanks() {
#ifdef CAPSPH_HAVE_MPI
  if (joined_) MPI_Finalize();
#endif
}

std::string StudyRanks::broadcast(const std::string& text) const {
#ifdef CAPSPH_HAVE_MPI
  if (size_ > 1) {
    std::uint64_t length = root() ? text.size() : 0;
    MPI_Request request;
    MPI_Ibcast(&length, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD, &request);
    wait_politely(request);
    std::string out = root() ? text : std::string(length, '\0');
    MPI_Ibcast(out.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD, &request);
    wait_politely(request);
    return out;
  }
#endif
  return text;
}

std::vector<std::string> StudyRanks::gather(const std::string& text) const {
#ifdef CAPSPH_HAVE_MPI
  if (size_ > 1) {
    int length = static_cast<int>(text.size());
    std::vector<int> lengths(root() ? static_cast<std::size_t>(size_) : 0);
    MPI_Request request;
    MPI_Igather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD, &request);
    wait_politely(request);
    std::vector<int> offsets(lengths.size(), 0);
    for (std::size_t r = 1; r < lengths.size(); ++r) offsets[r] = offsets[r - 1] + lengths[r - 1];
    std::string all(root() ? static_cast<std::size_t>(offsets.back() + lengths.back()) : 0, '\0');
    MPI_Igatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(),
                 MPI_CHAR, 0, MPI_COMM_WORLD, &request);
    wait_politely(request);
    std::vector<std::string> out;
    for (std::size_t r = 0; r < lengths.size(); ++r)
      out.push_back(
          all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
    return out;
  }
#endif
  return {text};
}

void StudyRanks::abort(int code) const {
#ifdef CAPSPH_HAVE_MPI
  if (joined_) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

std::string mpi_description() {
#ifdef CAPSPH_HAVE_MPI
  char version[MPI_MAX_LIBRARY_VERSION_STRING] = "";
  int length = 0;
  MPI_Get_library_version(version, &length);
  std::string text(version, static_cast<std::size_t>(length));
  if (const auto cut = text.find_first_of(",\n"); cut != std::string::npos) text.erase(cut);
  return "MPI: " + text + " (mpirun -np N capsph study FILE spreads the runs over N ranks)";
#else
  return "MPI: none (built without MPI: capsph study runs in one process)";
#endif
}

}  // namespace capsph
