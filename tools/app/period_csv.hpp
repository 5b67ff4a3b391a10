#pragma once
// `t800emu run --csv FILE`: one row a period, written as the periods end (so memory stays flat
// for 10^8 periods), with a header row. The columns (docs/results.md, "Per-period data"):
//   period        0 for the first
//   start_us      when the period's sample was taken, emulated us since the start (exact: 6 decimals = ps)
//   latency_us    sample to outputs, exact
//   level_N_ticks the timer ticks read around level N, as the report's level table counts them
//   deadline_met  1 if the latency is within the period kept, else 0
//   one column per output (tau1, tau2: N m), the shortest decimal that reads back as the same double
#include <string>

#include "emulator/program/program_record.hpp"
#include "tools/app/atomic_file.hpp"

namespace t800emu::app {

class PeriodCsv final : public program::PeriodObserver {
 public:
  explicit PeriodCsv(AtomicFile& file) : file_(file) {}
  void period(const program::ProgramRecord& record, const program::PeriodRow& row) override;
  // Writes the header if no period did (a run with none still gets one).
  void finish(const program::ProgramRecord& record);

 private:
  AtomicFile& file_;
  bool header_written_ = false;
  std::string line_;  // reused, so a row allocates nothing once warm
  void header(const program::ProgramRecord& record);
};

}  // namespace t800emu::app
