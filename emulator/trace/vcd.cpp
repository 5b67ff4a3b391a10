#include "emulator/trace/vcd.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

namespace t800emu::trace {
namespace {

// VCD identifiers: printable ASCII '!' .. '~', in base 94.
std::string identifier(std::size_t i) {
  std::string out;
  do {
    out += static_cast<char>('!' + i % 94);
    i /= 94;
  } while (i != 0);
  return out;
}

// A reference name without spaces or the characters viewers read as hierarchy or bit ranges.
std::string reference(std::string_view s) {
  std::string out;
  for (const char c : s) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    out += keep ? c : '_';
  }
  return out;
}

struct Change {
  std::int64_t at;
  std::size_t signal;
  std::uint64_t value;
};

}  // namespace

std::string vcd(const Timeline& t) {
  const auto& layout = t.layout;
  const std::size_t cpus = layout.processors.size();
  // Signals: processors first, then each link's wire driven by a, then by b.
  auto wire_signal = [&](std::size_t link, std::size_t side) { return cpus + 2 * link + side; };
  const std::size_t signals = cpus + 2 * layout.links.size();

  std::string out;
  out += "$version t800emu $end\n";
  out += fmt::format("$comment periods {}:{} from {} ps to {} ps{} $end\n", t.window.first, t.window.count, t.start.ps(),
                     t.end.ps(), t.dropped != 0 ? fmt::format("; {} events dropped past the bound", t.dropped) : "");
  out += "$comment process ids: 0 none (idle or switching)";
  for (std::size_t i = 0; i < t.processes.size(); ++i) {
    out += fmt::format("; {} {} on {}", i + 1, t.processes[i].name, t.processes[i].processor);
  }
  out += " $end\n$timescale 1ps $end\n$scope module t800emu $end\n$scope module processors $end\n";
  for (std::size_t i = 0; i < cpus; ++i) {
    out += fmt::format("$var integer 32 {} {} $end\n", identifier(i), reference(layout.processors[i]));
  }
  out += "$upscope $end\n$scope module links $end\n";
  for (std::size_t i = 0; i < layout.links.size(); ++i) {
    for (std::size_t s = 0; s < 2; ++s) {
      out += fmt::format("$var wire 1 {} {} $end\n", identifier(wire_signal(i, s)), reference(layout.links[i].wire_name(s)));
    }
  }
  out += "$upscope $end\n$upscope $end\n$enddefinitions $end\n";

  std::vector<Change> changes;
  for (std::size_t cpu = 0; cpu < t.slices.size(); ++cpu) {
    for (const auto& s : t.slices[cpu]) {
      changes.push_back({s.start.ps(), cpu, s.process});
      changes.push_back({s.end.ps(), cpu, 0});  // overridden by a slice starting at that instant
    }
  }
  for (std::size_t i = 0; i < t.packets.size(); ++i) {
    const std::int64_t bit = layout.links[i].bit_time.ps();
    for (const auto& p : t.packets[i]) {
      const bool data = p.kind == occam::LinkPacket::Kind::data;
      const std::size_t wire = wire_signal(i, data ? p.from : 1u - p.from);
      // Start bit, the data/ack flag, eight data bits least significant first, stop bit.
      std::array<std::uint64_t, 11> bits{1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0};
      std::size_t n = 2;
      if (data) {
        for (std::size_t b = 0; b < 8; ++b) bits[2 + b] = (p.value >> b) & 1u;
        n = 11;
      } else {
        bits[1] = 0;
      }
      std::uint64_t previous = 0;  // an idle line is low
      for (std::size_t k = 0; k < n; ++k) {
        if (bits[k] != previous) changes.push_back({p.start.ps() + bit * static_cast<std::int64_t>(k), wire, bits[k]});
        previous = bits[k];
      }
    }
  }
  // By time; at one instant, the last change of a signal wins (a slice's end, then the next's start).
  std::stable_sort(changes.begin(), changes.end(), [](const Change& x, const Change& y) { return x.at < y.at; });

  std::vector<std::uint64_t> value(signals, 0);
  auto format_value = [&](std::size_t s, std::uint64_t v) {
    return s < cpus ? fmt::format("b{:b} {}\n", v, identifier(s)) : fmt::format("{}{}\n", v, identifier(s));
  };
  std::size_t i = 0;
  // The instant's changes, each signal's last, in signal order.
  auto instant = [&](std::int64_t at, bool all) {
    std::vector<std::uint64_t> next = value;
    for (; i < changes.size() && changes[i].at == at; ++i) next[changes[i].signal] = changes[i].value;
    std::string text;
    for (std::size_t s = 0; s < signals; ++s) {
      if (all || next[s] != value[s]) text += format_value(s, next[s]);
    }
    value = std::move(next);
    return text;
  };
  // Changes before the window's start cannot be (slices are clipped, packets start in it).
  out += fmt::format("#{}\n$dumpvars\n", t.start.ps());
  out += instant(t.start.ps(), true);
  out += "$end\n";
  while (i < changes.size()) {
    const std::int64_t at = changes[i].at;
    const std::string text = instant(at, false);
    if (!text.empty()) out += fmt::format("#{}\n{}", at, text);
  }
  if (changes.empty() || changes.back().at < t.end.ps()) out += fmt::format("#{}\n", t.end.ps());
  return out;
}

}  // namespace t800emu::trace
