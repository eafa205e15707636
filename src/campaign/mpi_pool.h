#pragma once
// a sweep's cases over mpi ranks (open mpi from debian, or any mpi): rank 0 hands the next case
// to whichever rank asks, runs cases itself between its answers, and gathers the outcomes.
// every rank reads the plan itself and writes its cases into the shared --out folder (a file
// system all ranks see, as a cluster's scratch or home is); only case numbers and outcomes
// travel as messages.
#include <filesystem>
#include <vector>

#include "campaign/case_pool.h"

namespace talus::campaign {

// true when the process was started by mpirun / mpiexec / srun (an mpi launcher's
// environment), so that a plain `talus sweep` never initialises mpi.
bool mpi_launched();

// mpi for the life of the object (MPI_Init_thread .. MPI_Finalize).
class MpiWorld {
 public:
  MpiWorld(int* argc, char*** argv);
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // rank 0's value on every rank.
  int broadcast(int value) const;

 private:
  int rank_ = 0, size_ = 1;
};

// the cases over every rank, one case at a time per rank, o.threads threads each. rank 0
// returns the outcomes in plan order; the other ranks return an empty list.
std::vector<CaseOutcome> run_cases_mpi(const std::filesystem::path& root,
                                       const std::vector<Case>& cases, const PoolOptions& o,
                                       const MpiWorld& world);

}  // namespace talus::campaign
