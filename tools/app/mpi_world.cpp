#include "tools/app/mpi_world.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#ifdef T800EMU_HAVE_MPI
#include <mpi.h>
#endif

namespace t800emu::app {

bool launched_by_mpirun() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  return size != nullptr && std::atoi(size) > 1;
}

#ifdef T800EMU_HAVE_MPI

std::unique_ptr<MpiWorld> MpiWorld::join_if_launched() {
  if (!launched_by_mpirun()) return nullptr;
  int provided = 0;
  // Only the main thread calls MPI; the cases' threads never do.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return std::unique_ptr<MpiWorld>(new MpiWorld(rank, size));
}

MpiWorld::~MpiWorld() { MPI_Finalize(); }

std::vector<std::string> MpiWorld::gather(const std::string& mine) const {
  const long long n = static_cast<long long>(mine.size());
  std::vector<long long> sizes(rank_ == 0 ? size_ : 0);
  MPI_Gather(&n, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<std::string> out;
  if (rank_ != 0) {
    // In pieces below INT_MAX bytes: MPI counts are int.
    for (long long at = 0; at < n; at += 1 << 30) {
      const int part = static_cast<int>(std::min<long long>(n - at, 1 << 30));
      MPI_Send(mine.data() + at, part, MPI_CHAR, 0, 0, MPI_COMM_WORLD);
    }
    return out;
  }
  out.resize(static_cast<std::size_t>(size_));
  out[0] = mine;
  for (int r = 1; r < size_; ++r) {
    out[r].resize(static_cast<std::size_t>(sizes[r]));
    for (long long at = 0; at < sizes[r]; at += 1 << 30) {
      const int part = static_cast<int>(std::min<long long>(sizes[r] - at, 1 << 30));
      MPI_Recv(out[r].data() + at, part, MPI_CHAR, r, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    }
  }
  return out;
}

int MpiWorld::max(int mine) const {
  int out = mine;
  MPI_Allreduce(&mine, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

#else

std::unique_ptr<MpiWorld> MpiWorld::join_if_launched() {
  if (launched_by_mpirun()) throw std::runtime_error("this t800emu was built without MPI: run it without mpirun (docs/planning.md)");
  return nullptr;
}
MpiWorld::~MpiWorld() = default;
std::vector<std::string> MpiWorld::gather(const std::string& mine) const { return {mine}; }
int MpiWorld::max(int mine) const { return mine; }

#endif

}  // namespace t800emu::app
