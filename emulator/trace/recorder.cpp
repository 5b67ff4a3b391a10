#include "emulator/trace/recorder.hpp"

#include <algorithm>
#include <charconv>
#include <unordered_map>

namespace t800emu::trace {

Layout layout_of(const net::Network& network) {
  Layout out;
  for (const auto& p : network.processors()) out.processors.push_back(p->name());
  for (const auto& c : network.connections()) {
    out.links.push_back(LinkLayout{c.link->name(), {c.a, c.b}, {c.link_a, c.link_b}, c.link->bit_time()});
  }
  return out;
}

std::string LinkLayout::wire_name(std::size_t s) const {
  const std::size_t o = 1 - s;
  return node[s] + ".link" + std::to_string(port[s]) + " -> " + node[o] + ".link" + std::to_string(port[o]);
}

std::size_t Timeline::items() const {
  std::size_t n = marks.size() + spans.size();
  for (const auto& s : slices) n += s.size();
  for (const auto& p : packets) n += p.size();
  return n;
}

Recorder::Recorder(Window window, std::size_t max_events) : max_events_(max_events) {
  timeline_.window = window;
  started_ = window.first == 1;  // period 1's window includes the start-up
}

void Recorder::set_layout(Layout layout) {
  timeline_.layout = std::move(layout);
  cpus_.assign(timeline_.layout.processors.size(), Cpu{});
  timeline_.slices.assign(timeline_.layout.processors.size(), {});
  timeline_.packets.assign(timeline_.layout.links.size(), {});
  cpu_index_.clear();
  link_index_.clear();
  for (std::size_t i = 0; i < timeline_.layout.processors.size(); ++i) cpu_index_[timeline_.layout.processors[i]] = i;
  for (std::size_t i = 0; i < timeline_.layout.links.size(); ++i) link_index_[timeline_.layout.links[i].name] = i;
}

// A processor or link the layout does not name gets a track of its own (a probe set by hand).
std::size_t Recorder::processor_index(const std::string& name) {
  // Each processor passes its own name member: look it up by address first (checked, as a
  // caller's string may be another's later), by value only the first time.
  if (const auto hit = cpu_by_address_.find(&name); hit != cpu_by_address_.end() && timeline_.layout.processors[hit->second] == name) {
    return hit->second;
  }
  const std::size_t i = processor_index_by_name(name);
  cpu_by_address_[&name] = i;
  return i;
}

std::size_t Recorder::processor_index_by_name(const std::string& name) {
  const auto [it, added] = cpu_index_.try_emplace(name, timeline_.layout.processors.size());
  if (added) {
    timeline_.layout.processors.push_back(name);
    cpus_.emplace_back();
    timeline_.slices.emplace_back();
  }
  return it->second;
}

// By the process's address first (checked: a process that ended may leave its place to another).
std::uint32_t Recorder::process_id(const std::string& processor, const occam::Process& p) {
  const std::string& name = p.name();
  if (const auto hit = process_by_address_.find(&p); hit != process_by_address_.end()) {
    const auto& known = timeline_.processes[hit->second - 1];
    if (known.name == name && known.processor == processor) return hit->second;
  }
  const std::uint32_t id = process_id(processor, name);
  process_by_address_[&p] = id;
  return id;
}

std::uint32_t Recorder::process_id(const std::string& processor, const std::string& name) {
  const auto [it, added] = process_ids_.try_emplace({processor, name}, static_cast<std::uint32_t>(timeline_.processes.size() + 1));
  if (added) timeline_.processes.push_back({processor, name});
  return it->second;
}

bool Recorder::keep() {
  if (kept_ < max_events_) {
    ++kept_;
    return true;
  }
  ++timeline_.dropped;
  return false;
}

void Recorder::close(std::size_t cpu, sim::Time at) {
  Cpu& c = cpus_[cpu];
  if (!c.open) return;
  c.open = false;
  if (!started_) return;
  const sim::Time start = std::max(c.since, timeline_.start);
  const sim::Time end = ended_ ? std::min(at, timeline_.end) : at;
  // A slice of no time is a switch too (dispatched, then blocked at once): kept if in the window.
  // The run's last instant is in the window when the window ends with the run.
  const bool instant = c.since == at && (in_window(at) || (window_is_run_end_ && at == timeline_.end));
  if ((start < end || instant) && keep()) timeline_.slices[cpu].push_back({start, end, c.process, c.priority});
}

void Recorder::open(std::size_t cpu, std::uint32_t process, occam::Priority pri, sim::Time at) {
  cpus_[cpu] = Cpu{true, process, pri, at};
}

// Past the window, processors are not followed (their slices were closed at its end).
void Recorder::dispatch(const std::string& processor, const occam::Process& p, occam::Priority pri, sim::Time at) {
  if (ended_) return;
  const std::size_t cpu = processor_index(processor);
  close(cpu, at);
  open(cpu, process_id(processor, p), pri, at);
}

void Recorder::block(const std::string& processor, const occam::Process&, occam::Priority, sim::Time at) {
  if (ended_) return;
  close(processor_index(processor), at);
}

void Recorder::idle(const std::string& processor, sim::Time at) {
  if (ended_) return;
  const std::size_t cpu = processor_index(processor);
  close(cpu, at);
  open(cpu, 0, occam::Priority::low, at);
}

void Recorder::packet(const std::string& link, const occam::LinkPacket& packet) {
  if (!in_window(packet.start)) return;
  const auto [it, added] = link_index_.try_emplace(link, timeline_.layout.links.size());
  if (added) {
    const std::int64_t bits = packet.kind == occam::LinkPacket::Kind::data ? 11 : 2;
    timeline_.layout.links.push_back(LinkLayout{link, {"a", "b"}, {0, 0}, sim::Duration::ps((packet.end - packet.start).ps() / bits)});
    timeline_.packets.emplace_back();
  }
  if (keep()) timeline_.packets[it->second].push_back(packet);
}

void Recorder::mark(const occam::Process& p, std::string_view label, sim::Time at) {
  const Window& w = timeline_.window;
  std::uint64_t period = 0;
  if (label == "sample") {
    period = ++samples_;
    if (period == w.first && !started_) {
      started_ = true;
      timeline_.start = at;
    }
    if (period == w.first + w.count) {
      ended_ = true;
      timeline_.end = at;
      for (std::size_t cpu = 0; cpu < cpus_.size(); ++cpu) close(cpu, at);
    }
    if (period >= w.first && period <= w.first + w.count) sample_times_.push_back(at);
  }
  auto count = label_counts_.find(label);
  if (count == label_counts_.end()) {
    count = label_counts_.emplace(std::string(label), 0).first;
    if (label.starts_with("level ")) level_labels_.emplace_back(label);
  }
  period = ++count->second;
  if (period >= w.first && period < w.first + w.count) label_times_[{count->first, period}] = at;
  if (in_window(at) && keep()) timeline_.marks.push_back({std::string(label), process_id(p.where().name(), p), at});
}

namespace {
// "level 12" -> 12; labels that are not a number sort last.
std::uint32_t level_number(std::string_view label) {
  std::uint32_t n = 0;
  const auto digits = label.substr(6);
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  return ec == std::errc{} && end == digits.data() + digits.size() ? n : 0;
}
}  // namespace

const Timeline& Recorder::finish(sim::Time end) {
  if (!ended_) {
    ended_ = true;
    window_is_run_end_ = true;
    timeline_.end = end;
  }
  if (!started_) timeline_.start = timeline_.end;  // the run ended before the window
  started_ = true;
  for (std::size_t cpu = 0; cpu < cpus_.size(); ++cpu) close(cpu, timeline_.end);
  for (auto& packets : timeline_.packets) {
    std::stable_sort(packets.begin(), packets.end(), [](const occam::LinkPacket& x, const occam::LinkPacket& y) { return x.start < y.start; });
  }
  // Periods: from one sample to the next (or the window's end).
  const Window& w = timeline_.window;
  for (std::size_t i = 0; i < sample_times_.size() && i < w.count; ++i) {
    const sim::Time e = i + 1 < sample_times_.size() ? sample_times_[i + 1] : timeline_.end;
    timeline_.spans.push_back({w.first + i, 0, sample_times_[i], e});
  }
  // Levels: from a level's mark to the next mark of the same period ("level l+1" or "levels end").
  std::erase_if(level_labels_, [](const std::string& l) { return level_number(l) == 0; });
  std::sort(level_labels_.begin(), level_labels_.end(),
            [](const std::string& x, const std::string& y) { return level_number(x) < level_number(y); });
  for (std::uint64_t n = w.first; n < w.first + w.count; ++n) {
    for (std::size_t j = 0; j < level_labels_.size(); ++j) {
      const auto start = label_times_.find({level_labels_[j], n});
      if (start == label_times_.end()) continue;
      auto stop = label_times_.find({j + 1 < level_labels_.size() ? level_labels_[j + 1] : std::string("levels end"), n});
      if (stop == label_times_.end() && j + 1 < level_labels_.size()) stop = label_times_.find({"levels end", n});
      const sim::Time e = stop != label_times_.end() ? stop->second : timeline_.end;
      timeline_.spans.push_back({n, level_number(level_labels_[j]), start->second, e});
    }
  }
  std::stable_sort(timeline_.spans.begin(), timeline_.spans.end(),
                   [](const Timeline::Span& x, const Timeline::Span& y) { return x.level < y.level; });
  return timeline_;
}

}  // namespace t800emu::trace
