#pragma once
// The topology text format (docs/topology-format.md): a plain-data model of a transputer
// network and its parser. The parser expands replicators and arrays, applies defaults and
// does the checks that need only the file itself; the network builder does the rest and
// reports against the same SourceLocations with format_error().
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace t800emu::net {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 means "the file as a whole" (e.g. it cannot be opened)
  int column = 0;  // 1-based byte column of the offending token
};

enum class MemoryKind { onchip, external };
enum class Priority { high, low };

struct NodeSpec {
  std::string name;               // "master" or "worker[3]"
  std::string type = "T800";      // "T800" or "T805", as written
  std::string speed_mhz = "20";   // as written, one of "17.5", "20", "22.5", "25", "30", "35"
  MemoryKind memory = MemoryKind::onchip;  // the workspaces (MEMORY)
  MemoryKind code = MemoryKind::onchip;    // the code (CODE; as MEMORY when not given)
  int wait_states = 0;            // 0..15, only non-zero with external memory
  SourceLocation where;           // the node's name in its NODE line
};

struct LinkEnd {
  std::string node;  // a NodeSpec name
  int link = 0;      // 0..3
};

// The node name a link to the host's link adapter (`CONNECT p[link][0] TO HOST`) has at its
// far end, link 0: the adapter (an IMS C011/C012, or a B008 board's) has one link. HOST is a
// keyword, so no NODE can take the name.
inline constexpr std::string_view kHostNode = "HOST";

struct ConnectSpec {
  LinkEnd from, to;  // to.node is kHostNode for a link to the host
  int mbit_per_s = 10;  // 5, 10 or 20
  SourceLocation where;  // the CONNECT keyword
};

struct PlaceSpec {
  std::string process;  // "worker[3]", indices evaluated
  std::string node;     // a NodeSpec name
  Priority priority = Priority::low;
  SourceLocation where;  // the PLACE keyword
};

struct ParamSpec {
  std::string name;
  std::string value;     // as written: a number ("-1.5e3") or a word ("REAL32")
  SourceLocation where;  // the value, so its user can report a bad number there
  SourceLocation name_where;  // the name, for "unknown PARAM"
};

struct Topology {
  std::string file;  // name used in messages
  std::string program;
  SourceLocation program_where;
  std::vector<NodeSpec> nodes;        // in declaration order (arrays expanded)
  std::vector<ConnectSpec> connects;  // in file order after expansion
  std::vector<PlaceSpec> places;
  std::vector<ParamSpec> params;

  // Linear searches: networks are small and these are for look-ups, not inner loops.
  const NodeSpec* find_node(std::string_view name) const;
  const ParamSpec* find_param(std::string_view name) const;
  // The link from `node` to the host's link adapter, or null if that node has none.
  const ConnectSpec* host_link(std::string_view node) const;
};

// what() is the full "file:line:col: error: ..." message.
class TopologyError : public std::runtime_error {
 public:
  TopologyError(SourceLocation where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// Limits that keep mistaken or hostile files from hanging the parser or exhausting memory.
namespace topology_limits {
inline constexpr std::size_t max_file_bytes = 16u * 1024u * 1024u;
inline constexpr std::size_t max_line_bytes = 4096;
inline constexpr long max_array_size = 4096;                // elements of one [n] NODE array
inline constexpr std::size_t max_nodes = 4096;              // processors in the network; so at most
                                                            // 2 * 4096 links (each end once)
inline constexpr std::size_t max_places = 16384;            // PLACE statements after expansion
inline constexpr long max_expanded_statements = 1'000'000;  // statements run, counting each
                                                            // replicated copy and array element
inline constexpr long max_evaluated_terms = 50'000'000;     // numbers, names and operators
inline constexpr int max_par_depth = 64;                    // nested PAR replicators
inline constexpr long max_block_lines = 100'000;            // lines of one top-level PAR, held
inline constexpr long max_block_tokens = 1'000'000;         // in memory whole before it runs
inline constexpr int max_expression_depth = 64;             // nested parentheses / unary minus
}  // namespace topology_limits

// Parses a whole topology file held in memory. Throws TopologyError at the first error.
Topology parse_topology(std::string_view text, std::string_view file_name);

// Reads the file at path and parses it; unreadable files throw TopologyError with line 0
// ("path: error: cannot open file: No such file or directory").
Topology load_topology(const std::string& path);

// "file:line:col: error: message"; drops the column when it is 0, and line and column when
// the line is 0.
std::string format_error(const SourceLocation& where, std::string_view message);

}  // namespace t800emu::net
