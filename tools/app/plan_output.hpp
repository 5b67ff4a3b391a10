#pragma once
// What `t800emu plan` writes: the CSV (a header, then one row per case, appended in case order as
// cases complete, so an interrupted sweep's file holds whole rows only), the JSON (every case
// with its rank, written whole at the end) and the table of the best cases on stdout. Numbers are
// printed in full (the shortest text that reads back as the same double): the same results give
// the same bytes. docs/planning.md describes every column.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "emulator/plan/case_result.hpp"
#include "emulator/plan/case_set.hpp"
#include "emulator/plan/ranking.hpp"
#include "emulator/plan/sweep.hpp"

namespace t800emu::app {

// The columns every row has: the PARAMs any family sweeps (first appearance first) and the
// figures (the latency figures, then the metrics the program records).
struct PlanColumns {
  std::vector<std::string> params;
  std::vector<std::string> figures;
  bool cpu_speed = false, link_speed = false;
};

PlanColumns plan_columns(const plan::Sweep& sweep, const std::vector<std::string>& metric_keys);

std::string csv_header(const PlanColumns& columns);
std::string csv_row(const plan::Sweep& sweep, const PlanColumns& columns, const plan::Case& c, const plan::CaseResult& r,
                    const plan::CaseCost& cost);

// Every case in case order, each with its rank (1 = best), and the ranking.
std::string plan_json(const plan::Sweep& sweep, const std::vector<plan::Case>& cases, const std::vector<plan::CaseResult>& results,
                      const std::vector<plan::CaseCost>& costs, const std::vector<std::uint64_t>& ranking);

// The `top` best cases as a table, with a line saying how the cost is made.
std::string plan_table(const plan::Sweep& sweep, const std::vector<plan::Case>& cases, const std::vector<plan::CaseResult>& results,
                       const std::vector<plan::CaseCost>& costs, const std::vector<std::uint64_t>& ranking, std::size_t top);

// The failure's words or, for a case that ran but has no cost, why.
std::string case_note(const plan::CaseResult& r, const plan::CaseCost& cost);

}  // namespace t800emu::app
