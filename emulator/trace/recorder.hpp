#pragma once
// A probe that keeps a bounded window of a run for timeline viewers (docs/traces.md): what each
// processor runs (or that it is idle), every packet on every link wire, the program's marks,
// and the periods and levels those marks delimit. chrome_trace.hpp and vcd.hpp write it.
//
// The window is periods FIRST .. FIRST + COUNT - 1 (from 1), a period starting at the
// program's "sample" mark (occam::mark; the shipped mappings make it): from the FIRST-th sample
// (time 0 for FIRST = 1, so the start-up is in) to the (FIRST + COUNT)-th, or the end of the
// run. A program that never marks "sample" is traced from 0 to its end. Whatever the window,
// at most max_events items are kept; the rest are counted as dropped.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "emulator/net/network.hpp"
#include "emulator/occam/probe.hpp"
#include "emulator/sim/time.hpp"

namespace t800emu::trace {

struct Window {
  std::uint64_t first = 1;   // the first period traced, from 1
  std::uint64_t count = 10;  // how many
};
inline constexpr std::uint64_t kMaxWindowPeriods = 100'000;
inline constexpr std::size_t kDefaultMaxEvents = 250'000;

// What the tracks are: processors in the topology's order, each link's two wires.
struct LinkLayout {
  std::string name;     // Link::name(), as the probe gives it
  std::string node[2];  // the processors on side a and b
  int port[2] = {0, 0};  // their link numbers
  sim::Duration bit_time;
  // The wire driven by side s: "a.link0 -> b.link1".
  std::string wire_name(std::size_t s) const;
};
struct Layout {
  std::vector<std::string> processors;
  std::vector<LinkLayout> links;
};
Layout layout_of(const net::Network& network);

// What a window of a run was, in time order per track.
struct Timeline {
  struct Slice {  // a processor's CPU given to a process, or idle (process 0)
    sim::Time start, end;
    std::uint32_t process;  // index in processes, from 1; 0: idle
    occam::Priority priority;
  };
  struct Process {
    std::string processor, name;
  };
  struct Mark {
    std::string label;
    std::uint32_t process;
    sim::Time at;
  };
  struct Span {  // a period or a level, from its mark to the next
    std::uint64_t period;  // from 1
    std::uint32_t level;   // 0: the period itself; l: level l
    sim::Time start, end;
  };
  Layout layout;
  Window window;
  sim::Time start, end;                                    // of the window
  std::vector<Process> processes;                          // [id - 1]
  std::vector<std::vector<Slice>> slices;                  // [processor]
  std::vector<std::vector<occam::LinkPacket>> packets;     // [link], by start
  std::vector<Mark> marks;
  std::vector<Span> spans;                                 // periods, then levels, by start
  std::uint64_t dropped = 0;                               // items past max_events
  std::size_t items() const;
};

class Recorder final : public occam::Probe {
 public:
  explicit Recorder(Window window = {}, std::size_t max_events = kDefaultMaxEvents);

  // Before the run starts (the network exists once the session is built).
  void set_layout(Layout layout);
  // After the run (or its failure), at the kernel's last time: closes what is open.
  const Timeline& finish(sim::Time end);

  void dispatch(const std::string& processor, const occam::Process& p, occam::Priority pri, sim::Time at) override;
  void block(const std::string& processor, const occam::Process& p, occam::Priority pri, sim::Time at) override;
  void idle(const std::string& processor, sim::Time at) override;
  void packet(const std::string& link, const occam::LinkPacket& packet) override;
  void mark(const occam::Process& p, std::string_view label, sim::Time at) override;

 private:
  struct Cpu {
    bool open = false;  // a slice since `since`
    std::uint32_t process = 0;
    occam::Priority priority = occam::Priority::low;
    sim::Time since;
  };
  std::size_t processor_index(const std::string& name);
  std::size_t processor_index_by_name(const std::string& name);
  std::uint32_t process_id(const std::string& processor, const occam::Process& p);
  std::uint32_t process_id(const std::string& processor, const std::string& name);
  void close(std::size_t cpu, sim::Time at);
  void open(std::size_t cpu, std::uint32_t process, occam::Priority pri, sim::Time at);
  bool in_window(sim::Time t) const { return started_ && t >= timeline_.start && (!ended_ || t < timeline_.end); }
  bool keep();  // room for one more item

  std::size_t max_events_;
  std::size_t kept_ = 0;  // slices, packets and marks kept (periods and levels are not counted)
  Timeline timeline_;
  bool started_ = false, ended_ = false, window_is_run_end_ = false;
  std::uint64_t samples_ = 0;
  std::vector<Cpu> cpus_;
  std::map<std::string, std::size_t> cpu_index_, link_index_;
  std::map<std::pair<std::string, std::string>, std::uint32_t> process_ids_;
  std::unordered_map<const std::string*, std::size_t> cpu_by_address_;
  std::unordered_map<const occam::Process*, std::uint32_t> process_by_address_;
  // The marks of the window's periods, by label then period: the level spans, at the end.
  std::map<std::string, std::uint64_t, std::less<>> label_counts_;
  std::map<std::pair<std::string, std::uint64_t>, sim::Time> label_times_;
  std::vector<std::string> level_labels_;  // "level 1", "level 2", ... as seen
  std::vector<sim::Time> sample_times_;    // of the window's periods and the one after
};

}  // namespace t800emu::trace
