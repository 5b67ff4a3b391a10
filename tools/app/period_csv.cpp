#include "tools/app/period_csv.hpp"

#include <iterator>

#include <fmt/format.h>

namespace t800emu::app {

namespace {
// Picoseconds as microseconds with all six decimals: exact, and the same bytes on every host.
void append_us(std::string& out, std::int64_t ps) {
  const char* sign = ps < 0 ? "-" : "";
  const std::uint64_t v = ps < 0 ? static_cast<std::uint64_t>(-ps) : static_cast<std::uint64_t>(ps);
  fmt::format_to(std::back_inserter(out), "{}{}.{:06}", sign, v / 1'000'000, v % 1'000'000);
}
}  // namespace

void PeriodCsv::header(const program::ProgramRecord& record) {
  std::string h = "period,start_us,latency_us";
  for (const auto& l : record.levels) h += fmt::format(",level_{}_ticks", l.name);
  h += ",deadline_met";
  for (const auto& name : record.output_names) h += "," + name;
  h += "\n";
  file_.write(h);
  header_written_ = true;
}

void PeriodCsv::period(const program::ProgramRecord& record, const program::PeriodRow& row) {
  if (!header_written_) header(record);
  line_.clear();
  auto out = std::back_inserter(line_);
  fmt::format_to(out, "{},", row.period);
  append_us(line_, row.sampled.since_start().ps());
  line_ += ',';
  append_us(line_, row.latency.ps());
  for (std::size_t i = 0; i < record.levels.size(); ++i) fmt::format_to(out, ",{}", i < row.level_ticks.size() ? row.level_ticks[i] : 0);
  fmt::format_to(out, ",{}", row.deadline_met ? 1 : 0);
  for (std::size_t i = 0; i < record.output_names.size(); ++i) fmt::format_to(out, ",{}", i < row.outputs.size() ? row.outputs[i] : 0.0);
  line_ += '\n';
  file_.write(line_);
}

void PeriodCsv::finish(const program::ProgramRecord& record) {
  if (!header_written_) header(record);
}

}  // namespace t800emu::app
