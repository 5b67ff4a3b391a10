#include "emulator/trace/chrome_trace.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <tuple>

#include <fmt/format.h>

namespace t800emu::trace {
namespace {

// The three groups of tracks ("processes" in the format's words).
constexpr int kProcessors = 1, kLinks = 2, kProgram = 3;

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else out += c;
    }
  }
  return out + "\"";
}

// Microseconds with six decimals: one digit per picosecond, no rounding.
std::string us(std::int64_t ps) {
  const char* sign = ps < 0 ? "-" : "";
  const std::int64_t a = ps < 0 ? -ps : ps;
  return fmt::format("{}{}.{:06}", sign, a / 1'000'000, a % 1'000'000);
}

class Writer {
 public:
  void event(const std::string& body) {
    out_ += first_ ? "\n" : ",\n";
    out_ += body;
    first_ = false;
  }
  void track_group(int pid, std::string_view name) {
    event(fmt::format(R"({{"ph":"M","pid":{},"tid":0,"name":"process_name","args":{{"name":{}}}}})", pid, quoted(name)));
    event(fmt::format(R"({{"ph":"M","pid":{},"tid":0,"name":"process_sort_index","args":{{"sort_index":{}}}}})", pid, pid));
  }
  void track(int pid, std::size_t tid, std::string_view name) {
    event(fmt::format(R"({{"ph":"M","pid":{},"tid":{},"name":"thread_name","args":{{"name":{}}}}})", pid, tid, quoted(name)));
    event(fmt::format(R"({{"ph":"M","pid":{},"tid":{},"name":"thread_sort_index","args":{{"sort_index":{}}}}})", pid, tid, tid));
  }
  std::string& text() { return out_; }

 private:
  std::string out_;
  bool first_ = true;
};

}  // namespace

std::string chrome_trace(const Timeline& t) {
  Writer w;
  w.text() = "{\"traceEvents\":[";
  const auto& layout = t.layout;
  w.track_group(kProcessors, "processors");
  for (std::size_t i = 0; i < layout.processors.size(); ++i) w.track(kProcessors, i + 1, layout.processors[i]);
  w.track_group(kLinks, "links");
  for (std::size_t i = 0; i < layout.links.size(); ++i) {
    for (std::size_t s = 0; s < 2; ++s) w.track(kLinks, 2 * i + s + 1, layout.links[i].wire_name(s));
  }
  w.track_group(kProgram, "program");
  std::uint32_t levels = 0;
  for (const auto& span : t.spans) levels = std::max(levels, span.level);
  w.track(kProgram, 1, "periods");
  for (std::uint32_t l = 1; l <= levels; ++l) w.track(kProgram, l + 1, fmt::format("level {}", l));

  // Processors: who has the CPU, at which priority, or idle; the program's marks on them.
  for (std::size_t cpu = 0; cpu < t.slices.size(); ++cpu) {
    for (const auto& s : t.slices[cpu]) {
      const std::string when = fmt::format(R"("ts":{},"dur":{})", us(s.start.ps()), us((s.end - s.start).ps()));
      if (s.process == 0) {
        w.event(fmt::format(R"({{"ph":"X","pid":{},"tid":{},{},"name":"idle","cat":"idle"}})", kProcessors, cpu + 1, when));
      } else {
        const char* pri = occam::to_string(s.priority);
        w.event(fmt::format(R"({{"ph":"X","pid":{},"tid":{},{},"name":{},"cat":"{}","args":{{"priority":"{}"}}}})", kProcessors,
                            cpu + 1, when, quoted(t.processes[s.process - 1].name), pri, pri));
      }
    }
  }
  std::map<std::string, std::size_t> cpu_of;
  for (std::size_t i = 0; i < layout.processors.size(); ++i) cpu_of[layout.processors[i]] = i;
  for (const auto& m : t.marks) {
    const auto& p = t.processes[m.process - 1];
    w.event(fmt::format(R"({{"ph":"i","s":"t","pid":{},"tid":{},"ts":{},"name":{},"cat":"mark","args":{{"process":{}}}}})",
                        kProcessors, cpu_of.at(p.processor) + 1, us(m.at.ps()), quoted(m.label), quoted(p.name)));
  }

  // Links: each packet on the wire that carries it (data from the sender, acks back).
  // A message's flow: from its sender's processor at its first data packet's start to its
  // receiver's at its last data packet's end (the bytes of one message seen in the window).
  struct Message {
    sim::Time first, last;
    std::uint32_t bytes = 0;
  };
  std::map<std::tuple<std::size_t, std::size_t, std::uint64_t>, Message> messages;  // (link, from, message)
  for (std::size_t i = 0; i < t.packets.size(); ++i) {
    for (const auto& p : t.packets[i]) {
      const bool data = p.kind == occam::LinkPacket::Kind::data;
      const std::size_t wire = data ? p.from : 1u - p.from;
      const std::string when = fmt::format(R"("ts":{},"dur":{})", us(p.start.ps()), us((p.end - p.start).ps()));
      if (data) {
        w.event(fmt::format(R"({{"ph":"X","pid":{},"tid":{},{},"name":"data","cat":"link","args":{{"message":{},"byte":{},"value":{}}}}})",
                            kLinks, 2 * i + wire + 1, when, p.message, p.byte, p.value));
        auto [it, added] = messages.try_emplace({i, p.from, p.message}, Message{p.start, p.end, 0});
        it->second.first = std::min(it->second.first, p.start);
        it->second.last = std::max(it->second.last, p.end);
        ++it->second.bytes;
      } else {
        w.event(fmt::format(R"({{"ph":"X","pid":{},"tid":{},{},"name":"ack","cat":"link","args":{{"message":{},"byte":{}}}}})",
                            kLinks, 2 * i + wire + 1, when, p.message, p.byte));
      }
    }
  }
  std::uint64_t flow = 0;
  for (const auto& [key, m] : messages) {
    const auto& [link, from, message] = key;
    const auto& l = layout.links[link];
    const auto out = cpu_of.find(l.node[from]), in = cpu_of.find(l.node[1 - from]);
    if (out == cpu_of.end() || in == cpu_of.end()) continue;
    ++flow;
    const std::string name = quoted(fmt::format("message {} {}", message, l.wire_name(from)));
    w.event(fmt::format(R"({{"ph":"s","id":{},"pid":{},"tid":{},"ts":{},"name":{},"cat":"message","args":{{"bytes":{}}}}})", flow,
                        kProcessors, out->second + 1, us(m.first.ps()), name, m.bytes));
    w.event(fmt::format(R"({{"ph":"f","bp":"e","id":{},"pid":{},"tid":{},"ts":{},"name":{},"cat":"message"}})", flow, kProcessors,
                        in->second + 1, us(m.last.ps()), name));
  }

  // The program: periods, and each level from its mark to the next mark of its period.
  for (const auto& s : t.spans) {
    const std::string when = fmt::format(R"("ts":{},"dur":{})", us(s.start.ps()), us((s.end - s.start).ps()));
    const std::string name = s.level == 0 ? fmt::format("period {}", s.period) : fmt::format("level {}", s.level);
    w.event(fmt::format(R"({{"ph":"X","pid":{},"tid":{},{},"name":"{}","cat":"{}","args":{{"period":{}}}}})", kProgram,
                        s.level + 1, when, name, s.level == 0 ? "period" : "level", s.period));
  }

  w.text() += fmt::format("\n],\n\"displayTimeUnit\":\"ns\",\n\"otherData\":{{\"generator\":\"t800emu\",\"periods\":\"{}:{}\","
                          "\"window_start_us\":\"{}\",\"window_end_us\":\"{}\",\"dropped_events\":{}}}}}\n",
                          t.window.first, t.window.count, us(t.start.ps()), us(t.end.ps()), t.dropped);
  return w.text();
}

}  // namespace t800emu::trace
