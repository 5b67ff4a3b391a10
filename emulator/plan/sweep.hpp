#pragma once
// A sweep: the cases the planning level runs to select a controller and its parameters by
// simulation (the paper's first level, Fig. 2), and the cost that ranks them. It is plain data,
// read from a sweep file (sweep_file.hpp, docs/planning.md) and expanded into cases
// (case_set.hpp). Every value keeps where it was written, so that the session's own checks of a
// PARAM report the sweep file's line and column.
#include <cstdint>
#include <string>
#include <vector>

#include "emulator/net/topology.hpp"

namespace t800emu::plan {

// The values one PARAM takes across a family's cases.
struct Axis {
  enum class Kind { list, uniform, log_uniform };
  std::string name;
  Kind kind = Kind::list;
  std::vector<std::string> values;  // list (a grid is expanded into one): as a PARAM line writes them
  double low = 0, high = 0;         // uniform, log_uniform: drawn per case
  net::SourceLocation name_where, where;
  std::vector<net::SourceLocation> value_where;  // each list value's, when written one by one
  bool random() const { return kind != Kind::list; }
};

// A group of cases sharing their PARAM axes: every combination of its list axes, each with
// `samples` draws of its random axes.
struct Family {
  std::string name;
  std::vector<Axis> axes;  // the sweep's [param] axes, then the family's own (which replace them)
  std::uint64_t samples = 1;
  net::SourceLocation where;
};

// A value of the topology that is not a PARAM: processor and link speeds, as written.
struct Choice {
  std::string value;
  net::SourceLocation where;
};

struct TopologyChoice {
  std::string path;   // as written in the sweep file (reports name it so)
  std::string file;   // the path the file is read from (relative to the sweep file's folder)
  net::SourceLocation where;
};

// cost = sum of weight * figure + deadline_penalty * (deadline misses / periods)
struct CostWeight {
  std::string key;  // a figure: a latency key (case_result.hpp) or a metric the program records
  double weight = 0;
  net::SourceLocation where;
};

struct Cost {
  std::vector<CostWeight> weights;
  double deadline_penalty = kDefaultDeadlinePenalty;
  // A whole period missed costs the same as 1000 units of the weighted figures: with tracking
  // error in rad at weight 1, one missed deadline in a thousand periods costs 1 rad.
  static constexpr double kDefaultDeadlinePenalty = 1000;
};

struct Sweep {
  std::string file;  // as given
  std::vector<TopologyChoice> topologies;
  std::vector<Choice> cpu_speeds;   // empty: each NODE's SPEED as the topology writes it
  std::vector<Choice> link_speeds;  // empty: each CONNECT's SPEED
  std::uint64_t seed = 1;
  std::vector<Family> families;
  Cost cost;
};

// Bounds that keep a mistaken file from exhausting memory or time before anything runs.
namespace sweep_limits {
inline constexpr std::uint64_t max_cases = 1'000'000;
inline constexpr std::size_t max_file_bytes = 1024u * 1024u;
}  // namespace sweep_limits

}  // namespace t800emu::plan
