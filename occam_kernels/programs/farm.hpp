#pragma once
// The paper's computer farm (§4.4, Figures 4-5): a master sequences the four levels and sends
// each free worker a work message (operation code and operands, operations.hpp); the worker,
// which holds the whole program (MDSI), evaluates that one unit and sends the results back.
// Workers sit on a tree of links rooted at the master (Figure 5's chain is the thinnest tree);
// each worker transputer runs three processes: a distributor (keeps a work message addressed
// to its worker, passes the others on towards theirs), a collector (merges its worker's results
// with those from further out and passes them towards the master) and the worker.
//
// Protocol (docs/kernels.md), one occam communication each:
//   work:   [3]INT32 header (operation, worker, n), then [n]REAL operands when n > 0
//   result: [3]INT32 header (operation, worker, n), then [n]REAL results when n > 0
// Operation kStop ends a worker; its collector passes it on as the worker's last result.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "emulator/occam/channel.hpp"
#include "emulator/sim/task.hpp"
#include "occam_kernels/programs/periodic.hpp"

namespace t800emu::kernels {

// Wire bytes of one communication: 3 INT32s, or up to kFarmMaxValues REAL64s.
inline constexpr std::size_t kFarmMaxValues = 16;
using FarmPacket = std::array<std::byte, kFarmMaxValues * 8>;
using FarmChannel = occam::Channel<FarmPacket>;
inline constexpr std::uint32_t kFarmHeaderBytes = 12;
inline constexpr std::int32_t kStop = -1;

// Where each worker is, seen from the master: workers are numbered nearest first, and
// route[w] is the master's child link (index into its down/up channels) that leads to w.
struct FarmRoutes {
  std::vector<std::size_t> route;
  std::vector<std::size_t> order;  // workers, nearest the master first (the master's search order)
};

// One worker transputer's routing processes. route[w]: kLocal if w is this node's worker, else
// the child (index into down/up) whose subtree holds w; -1 for workers elsewhere.
struct FarmNode {
  static constexpr int kLocal = -2;
  int worker = 0;
  std::vector<int> route;
  std::size_t subtree_workers = 1;  // this worker and all beyond it
  std::uint32_t value_bytes = 4;    // REAL32 4, REAL64 8
  FarmChannel* from_parent = nullptr;
  FarmChannel* to_parent = nullptr;
  std::vector<FarmChannel*> down, up;  // to and from the children
  FarmChannel* to_worker = nullptr;
  FarmChannel* from_worker = nullptr;
};

sim::Task farm_distributor(occam::Process& p, t800::MemoryConfig memory, FarmNode node);
sim::Task farm_collector(occam::Process& p, t800::MemoryConfig memory, FarmNode node);

}  // namespace t800emu::kernels
