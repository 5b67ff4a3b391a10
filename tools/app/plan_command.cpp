#include "tools/app/plan_command.hpp"

#include <atomic>
#include <bit>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <cerrno>
#include <exception>
#include <thread>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "emulator/plan/case_run.hpp"
#include "emulator/plan/case_set.hpp"
#include "emulator/plan/ranking.hpp"
#include "emulator/plan/sweep_file.hpp"
#include "occam_kernels/programs/shipped.hpp"
#include "tools/app/atomic_file.hpp"
#include "tools/app/case_pool.hpp"
#include "tools/app/mpi_world.hpp"
#include "tools/app/plan_output.hpp"
#include "tools/app/progress.hpp"

namespace t800emu::app {
namespace {

constexpr int kOk = 0, kUsageError = 2, kInternalError = 3;

// Set by SIGINT and SIGTERM. A signal handler can reach nothing else, hence a global; only the
// plan command installs the handler.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void on_stop_signal(int) { g_stop.store(true); }

// The periods of the run that learns which metrics a family's program records (the CSV's
// columns must be known before the first row).
constexpr const char* kProbePeriods = "2";
constexpr std::size_t kProbeTries = 16;

// Results between ranks: JSON with each double as its 64 bits, so that NaN and infinities cross
// unchanged and every value is exact.
nlohmann::json encode(const std::vector<std::uint64_t>& indices, const std::vector<plan::CaseResult>& results) {
  auto out = nlohmann::json::array();
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    nlohmann::json keys = nlohmann::json::array(), values = nlohmann::json::array();
    for (const auto& f : r.figures) {
      keys.push_back(f.key);
      values.push_back(std::bit_cast<std::uint64_t>(f.value));
    }
    out.push_back({{"i", indices[i]}, {"ok", r.ok}, {"failure", r.failure}, {"periods", std::bit_cast<std::uint64_t>(r.periods)},
                   {"keys", keys}, {"values", values}});
  }
  return out;
}

void decode(const std::string& text, std::vector<std::optional<plan::CaseResult>>& into) {
  for (const auto& e : nlohmann::json::parse(text)) {
    plan::CaseResult r;
    r.ok = e.at("ok").get<bool>();
    r.failure = e.at("failure").get<std::string>();
    r.periods = std::bit_cast<double>(e.at("periods").get<std::uint64_t>());
    const auto& keys = e.at("keys");
    const auto& values = e.at("values");
    for (std::size_t k = 0; k < keys.size(); ++k) {
      r.figures.push_back({keys.at(k).get<std::string>(), std::bit_cast<double>(values.at(k).get<std::uint64_t>())});
    }
    into.at(e.at("i").get<std::uint64_t>()) = std::move(r);
  }
}

// What each family's program records, learnt from a short run of its first case (or of the next
// ones, up to kProbeTries, while they fail).
std::vector<std::string> metric_keys(const session::Registry& registry, const plan::Sweep& sweep,
                                     const std::vector<net::Topology>& topologies, const std::vector<plan::Case>& cases,
                                     bool& learnt) {
  std::vector<std::string> keys;
  learnt = false;
  std::size_t family = SIZE_MAX, tries = 0;
  bool found = false;
  for (const auto& c : cases) {
    if (c.family != family) {
      family = c.family;
      tries = 0;
      found = false;
    }
    if (found || tries++ >= kProbeTries) continue;
    plan::Case probe = c;
    probe.settings.push_back({"periods", kProbePeriods, {sweep.file}, {sweep.file}});
    const auto r = plan::run_case(registry, topologies, probe);
    if (!r || !r->ok) continue;
    found = learnt = true;
    const auto& fixed = plan::latency_figure_keys();
    for (const auto& f : r->figures) {
      if (std::find(fixed.begin(), fixed.end(), f.key) == fixed.end() && std::find(keys.begin(), keys.end(), f.key) == keys.end()) {
        keys.push_back(f.key);
      }
    }
  }
  return keys;
}

class CsvFile {
 public:
  ~CsvFile() {
    if (file_ != nullptr) std::fclose(file_);
  }
  bool open(const std::string& path, std::string& error) {
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) error = fmt::format("cannot write {}: {}", path, cannot_create_reason(path, errno));
    return file_ != nullptr;
  }
  // Each row is flushed whole, so that a stopped sweep's file ends at a row's end.
  void write(const std::string& text) {
    if (file_ == nullptr) return;
    std::fwrite(text.data(), 1, text.size(), file_);
    std::fflush(file_);
  }
  bool close(std::string& error, const std::string& path) {
    if (file_ == nullptr) return true;
    const bool ok = std::ferror(file_) == 0;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok || !closed) error = fmt::format("cannot write {}", path);
    return ok && closed;
  }

 private:
  std::FILE* file_ = nullptr;
};

int run_plan(const PlanRequest& request, const MpiWorld* world) {
  const bool lead = world == nullptr || world->rank() == 0;
  const auto say = [&](const std::string& text) {
    if (lead) fmt::print(stderr, "{}\n", text);
  };
  session::Registry registry;
  kernels::register_shipped(registry);
  plan::Sweep sweep;
  std::vector<net::Topology> topologies;
  std::vector<plan::Case> cases;
  std::vector<std::string> metrics;
  try {
    sweep = plan::load_sweep(request.sweep);
    topologies = plan::load_topologies(sweep);
    cases = plan::expand(sweep);
    for (const auto& c : cases) plan::check(registry, topologies, c);  // the session's checks, before any run
    bool learnt = false;
    metrics = metric_keys(registry, sweep, topologies, cases, learnt);
    if (learnt) {
      const auto& fixed = plan::latency_figure_keys();
      for (const auto& w : sweep.cost.weights) {
        if (std::find(fixed.begin(), fixed.end(), w.key) != fixed.end() ||
            std::find(metrics.begin(), metrics.end(), w.key) != metrics.end()) {
          continue;
        }
        std::string known;
        for (const auto& k : fixed) known += (known.empty() ? "" : ", ") + k;
        for (const auto& k : metrics) known += ", " + k;
        throw net::TopologyError(w.where, fmt::format("cost weight '{}' is not a figure the cases report (expected {})", w.key, known));
      }
    }
  } catch (const net::TopologyError& e) {
    say(e.what());
    return kUsageError;
  }
  const PlanColumns columns = plan_columns(sweep, metrics);

  // The files are opened before any case runs: a missing folder costs no emulation.
  AtomicFile json;
  CsvFile csv;
  if (lead) {
    std::string error;
    if ((!request.json.empty() && !json.open(request.json, error)) || (!request.csv.empty() && !csv.open(request.csv, error))) {
      say(fmt::format("t800emu: error: {}", error));
      if (world != nullptr) world->max(kUsageError);
      return kUsageError;
    }
    csv.write(csv_header(columns));
  }
  if (world != nullptr && world->max(kOk) != kOk) return kUsageError;  // rank 0 could not open its files

  std::vector<std::uint64_t> mine;
  for (std::uint64_t i = 0; i < cases.size(); ++i) {
    if (world == nullptr || static_cast<int>(i % static_cast<std::uint64_t>(world->size())) == world->rank()) mine.push_back(i);
  }
  g_stop.store(false);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  struct sigaction old_int {}, old_term {};
  sigaction(SIGINT, &action, &old_int);
  sigaction(SIGTERM, &action, &old_term);

  std::unique_ptr<ProgressLine> progress;
  if (world == nullptr && isatty(STDERR_FILENO) == 1) progress = std::make_unique<ProgressLine>(stderr, mine.size(), "cases");
  CasePool pool;
  pool.run = [&](const session::Registry& r, std::uint64_t i) { return plan::run_case(r, topologies, cases[i], &g_stop); };
  if (world == nullptr) {
    pool.in_order = [&](std::uint64_t i, const plan::CaseResult& r) {
      csv.write(csv_row(sweep, columns, cases[i], r, plan::cost_of(sweep.cost, r)));
    };
  }
  if (progress) pool.progress = [&](std::uint64_t done) { progress->update(done); };
  const unsigned jobs = request.jobs.value_or(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<plan::CaseResult> done = pool.run_all(mine, jobs, g_stop);
  if (progress) progress->clear();
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);

  std::vector<plan::CaseResult> results;
  if (world == nullptr) {
    results = std::move(done);
  } else {
    const auto texts = world->gather(encode(mine, done).dump());
    if (!lead) return world->max(g_stop.load() ? kPlanInterrupted : kOk);
    std::vector<std::optional<plan::CaseResult>> all(cases.size());
    for (const auto& t : texts) decode(t, all);
    for (auto& r : all) {
      if (!r) break;  // a rank stopped early: only the whole prefix counts
      results.push_back(std::move(*r));
    }
    for (std::size_t i = 0; i < results.size(); ++i) {
      csv.write(csv_row(sweep, columns, cases[i], results[i], plan::cost_of(sweep.cost, results[i])));
    }
  }
  std::string error;
  const bool interrupted = results.size() < cases.size();
  if (!csv.close(error, request.csv)) {
    say(fmt::format("t800emu: error: {}", error));
    if (world != nullptr) world->max(kUsageError);
    return kUsageError;
  }
  if (interrupted) {
    say(fmt::format("t800emu: interrupted: {} of {} cases done{}", results.size(), cases.size(),
                    request.csv.empty() ? "" : fmt::format(", their rows are in {}", request.csv)));
    if (world != nullptr) world->max(kPlanInterrupted);
    return kPlanInterrupted;
  }
  std::vector<plan::CaseCost> costs;
  for (const auto& r : results) costs.push_back(plan::cost_of(sweep.cost, r));
  const auto ranking = plan::rank(costs);
  if (!request.json.empty()) {
    json.write(plan_json(sweep, cases, results, costs, ranking));
    if (!json.commit(error)) {
      say(fmt::format("t800emu: error: {}", error));
      if (world != nullptr) world->max(kUsageError);
      return kUsageError;
    }
  }
  const std::string table = plan_table(sweep, cases, results, costs, ranking, request.top);
  std::fwrite(table.data(), 1, table.size(), stdout);
  std::fflush(stdout);
  return world != nullptr ? world->max(kOk) : kOk;
}

}  // namespace

int plan_command(const PlanRequest& request) {
  std::unique_ptr<MpiWorld> world;
  try {
    world = MpiWorld::join_if_launched();
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "t800emu: error: {}\n", e.what());
    return kUsageError;
  }
  try {
    return run_plan(request, world.get());
  } catch (const std::exception& e) {
    fmt::print(stderr, "t800emu: internal error (please report it): {}\n", e.what());
    return kInternalError;
  }
}

}  // namespace t800emu::app
