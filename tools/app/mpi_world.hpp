#pragma once
// The ranks of an `mpirun` launch (OpenMPI): `t800emu plan` splits its cases across them and
// gathers every result to rank 0. MPI is initialised only when the process was started by
// mpirun (OMPI_COMM_WORLD_SIZE in the environment), so a plain run never pays for it; a build
// without MPI (T800EMU_HAVE_MPI undefined) refuses a launch of more than one rank.
#include <memory>
#include <string>
#include <vector>

namespace t800emu::app {

class MpiWorld {
 public:
  // The launch's world, or null when not started by mpirun (or with one rank). Throws
  // std::runtime_error when started by mpirun with several ranks but built without MPI.
  static std::unique_ptr<MpiWorld> join_if_launched();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  ~MpiWorld();

  int rank() const { return rank_; }
  int size() const { return size_; }
  // Every rank's text, by rank, at rank 0; empty at the others.
  std::vector<std::string> gather(const std::string& mine) const;
  // The largest of every rank's value, at every rank (an exit code).
  int max(int mine) const;

 private:
  MpiWorld(int rank, int size) : rank_(rank), size_(size) {}
  int rank_ = 0, size_ = 1;
};

// Whether the environment says this process is one of several mpirun ranks.
bool launched_by_mpirun();

}  // namespace t800emu::app
