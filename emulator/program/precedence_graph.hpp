#pragma once
// The precedence graph of a controller (the paper's §4.2 method, which its authors did by
// hand): from the operations' reads and writes, each operation's level as soon as possible, the
// work per level in cycles, the critical path and the parallelism profile.
//
// An operation depends on the last operation before it (in program order) that writes a
// variable it reads; the sample, the history and the parameters depend on nothing. An
// expression's level is one more than the deepest expression it depends on. A library call
// computed once is a shared sub-expression: it takes the level of what it reads, and an
// expression that uses it stays at that level (as where the call is written inside the
// expression), so both readings of the 2-DOF controller give the paper's four levels.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "emulator/program/controller.hpp"

namespace t800emu::program {

struct PrecedenceGraph {
  struct Level {
    int level = 0;
    std::vector<std::size_t> operations;  // in program order
    std::uint64_t cycles = 0;             // all its operations' work
    std::uint64_t widest_cycles = 0;      // its longest operation
  };
  std::vector<int> level_of;                             // per operation, 1-based
  std::vector<std::vector<std::size_t>> depends_on;      // per operation, in program order
  std::vector<std::uint64_t> cycles;                     // per operation (0 if not measured)
  std::vector<Level> levels;
  std::vector<std::size_t> critical_path;                // operations, first to last
  std::uint64_t critical_path_cycles = 0;
  std::uint64_t total_cycles = 0;
  double parallelism() const {  // average: total work over the critical path
    return critical_path_cycles > 0 ? static_cast<double>(total_cycles) / static_cast<double>(critical_path_cycles) : 0;
  }
};

// cycles: one per operation, or empty (levels and dependencies only).
PrecedenceGraph precedence_graph(const ControllerShape& shape, std::span<const std::uint64_t> cycles = {});

enum class GraphFormat { text, json, dot };
std::string format_graph(const ControllerShape& shape, const PrecedenceGraph& graph, GraphFormat format,
                         const std::string& clock_grade = "20");

}  // namespace t800emu::program
