#pragma once
// The processes of a `capsph study` launched by mpirun or srun (docs/study.md, "Over MPI"): each
// rank runs its share of the study's runs as child processes with its own threads (study/
// run_schedule.hpp); rank 0 relaxes the scene, decides what runs, gathers the outcomes and writes
// the report. The ranks exchange only short texts, and wait for each other without spinning so
// the cores stay with the runs. Without a launcher, or in a build without MPI, there is one rank;
// a build without MPI refuses a launch of several processes (each would run the whole study into
// the same directory).
#include <string>
#include <vector>

namespace capsph {

class StudyRanks {
 public:
  // Joins the MPI job when an MPI launcher started this process (its environment says so).
  // Throws std::invalid_argument when several processes were launched but the build has no MPI.
  StudyRanks();
  ~StudyRanks();
  StudyRanks(const StudyRanks&) = delete;
  StudyRanks& operator=(const StudyRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  const std::string& host() const { return host_; }

  // Rank 0's `text`, on every rank (the others' argument is ignored).
  std::string broadcast(const std::string& text) const;
  // Every rank's `text` in rank order, on rank 0; empty on the others.
  std::vector<std::string> gather(const std::string& text) const;
  // Ends the processes of every rank with `code` (a failure the other ranks cannot wait out).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
  bool joined_ = false;  // MPI_Init was called
  std::string host_;
};

// What `capsph --version` says: "MPI: Open MPI v4.1.4, ..." or "MPI: none (...)".
std::string mpi_description();

}  // namespace capsph
