// t800emu: the command line. Argument parsing only; the work is in the library (emulator/session).
// Exit codes (README.md, docs/reliability.md): 0 success, 1 emulation error (deadlock, a
// process failed, time bound reached), 2 usage or input error, 3 internal error (a bug).
#include <charconv>
#include <cmath>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

#include <boost/program_options.hpp>
#include <fmt/format.h>

#include "emulator/net/topology.hpp"
#include "emulator/picture/comparison_svg.hpp"
#include "emulator/report/comparison.hpp"
#include "emulator/report/run_summary.hpp"
#include "emulator/t800/cost_table.hpp"
#include "emulator/program/precedence_graph.hpp"
#include "emulator/session/scenario.hpp"
#include "emulator/trace/chrome_trace.hpp"
#include "emulator/trace/recorder.hpp"
#include "emulator/trace/trace_file.hpp"
#include "emulator/trace/vcd.hpp"
#include "occam_kernels/programs/shipped.hpp"
#include "tools/app/atomic_file.hpp"
#include "tools/app/call_command.hpp"
#include "tools/app/check_command.hpp"
#include "tools/app/occam_run_command.hpp"
#include "emulator/occam2run/occam_program.hpp"
#include "tools/app/default_topology.hpp"
#include "tools/app/eval_command.hpp"
#include "tools/app/period_csv.hpp"
#include "tools/app/plan_command.hpp"
#include "tools/app/pictures.hpp"
#include "tools/app/progress.hpp"
#include "tools/app/serve_command.hpp"

#include <nlohmann/json.hpp>

namespace po = boost::program_options;
using namespace t800emu;

namespace {

// The file a setting made here is reported against (program::ParameterSetting::where); errors
// found there are printed as the command line's own.
const std::string kCommandLine = "command line";

constexpr int kOk = 0, kEmulationError = 1, kUsageError = 2, kInternalError = 3;

// --max-time bounds, the same as PARAM max.time.s (session_parameters, emulator/session/session.cpp).
constexpr double kMinMaxTimeS = 1e-6, kMaxMaxTimeS = 1e5;

const char* kUsage = R"(usage: t800emu [run] [TOPOLOGY] [options]
       t800emu compare TOPOLOGY TOPOLOGY... [options]
       t800emu graph [TOPOLOGY] [--format text|json|dot]
       t800emu kernels [--format text|json]
       t800emu costs [--format text|json]
       t800emu eval --robot R [--kernel K] --q Q1,Q2,.. --qd .. --qdd .. [--precision P] [--format text|json]
       t800emu costs --call NAME --arg X [--format text|json]
       t800emu plan SWEEP [--jobs N] [--csv FILE] [--json FILE] [--top K]
       t800emu serve [TOPOLOGY] --listen [ADDRESS:]PORT [--pacing lockstep|realtime] [--clients N]
       t800emu plant [TOPOLOGY] --connect ADDRESS:PORT
       t800emu check FILE.occ
       t800emu run FILE.occ [--priority low|high] [--speed MHZ] [--memory onchip|external] [--wait N]
                            [--max-time S] [--report FILE]
       t800emu --help | --version

With no topology, runs the embedded default: the paper's case study (topologies/single.top),
the 2-DOF inverse-dynamics controller on one T800-20 with on-chip RAM, 1 ms period.

  run TOPOLOGY   emulate the network a topology file describes and report its timings
  compare A B... run each topology with the same options; one table, the speedup of each
                 relative to the first (worst latency) and a one-line conclusion
  graph          the precedence graph of the topology's controller (the paper's section 4.2):
                 levels as soon as possible, cycles per operation, critical path, parallelism
  kernels        the registered programs and controllers with their parameters
  plan SWEEP     run every case of a sweep file (docs/planning.md) on all cores (and across
                 mpirun's ranks), rank them by the sweep's cost, print the best; exit 130 if
                 interrupted (the CSV keeps the whole rows of the cases done)
  costs          print the T800 cost table (every cycle count and its source)
  eval           one inverse-dynamics kernel at one state: the torques and the cycles it costs
                 (robots: paper, twolink, cicese, slotine-li, puma560; kernels: newton-euler,
                 closed-form for the paper's arm)
  costs          print the T800 cost table (every cycle count and its source); with --call
                 and --arg, the cycles of one maths library call at one argument
  serve          emulate the topology with its plant at the far end of the host link, a TCP
                 connection (docs/real-time.md): one run per client, each report on stdout
  plant          run the topology's robot simulator against a serving emulator
  check FILE.occ parse and check an occam 2 program: silent and exit 0 when it is correct,
                 else file:line:column: error: ... and exit 2 (docs/occam.md)
  run FILE.occ   run an occam 2 program's last PROC on one T800: its screen on stdout, its
                 keyboard from stdin, the summary on stderr (docs/occam.md, "Running")

Any parameter of the program or its controller (t800emu kernels lists them) can be set with
--param NAME=VALUE, as a topology's PARAM line would; the command line wins.
)";

// Runs a session to its report; on a terminal, with a progress line while it runs (stepped by
// Session::advance: the same events, so the same report).
report::RunSummary run_with_progress(session::Session& run, bool progress) {
  if (!progress || run.period_s() <= 0) return run.finish();
  app::ProgressLine line(stderr, run.periods());
  const auto period_ps = static_cast<std::int64_t>(run.period_s() * 1e12);
  std::int64_t step_periods = 16;  // grown while a step takes little wall time
  sim::Time at = run.network().kernel().now();
  for (;;) {
    const auto wall = std::chrono::steady_clock::now();
    at = at + sim::Duration::ps(step_periods * period_ps);
    if (run.advance(at) != sim::Kernel::Outcome::time_limit || at >= run.time_bound()) break;
    line.update(run.record().periods);
    if (std::chrono::steady_clock::now() - wall < std::chrono::milliseconds(20) && step_periods < (1 << 20)) step_periods *= 2;
  }
  line.clear();
  return run.finish();  // the outcome (deadlock, time bound) and the report
}

// Option values are read as text and checked here, so that a message names the value as the
// user wrote it (program_options would read "-1" into an unsigned as 18446744073709551615).
bool parse_periods(const std::string& text, std::uint64_t& periods, std::string& error) {
  const auto out_of_range = [&] {
    error = fmt::format("--periods {} is out of range (expected 1 .. {})", text, session::kMaxPeriods);
    return false;
  };
  const std::size_t sign = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  if (sign == text.size() || text.find_first_not_of("0123456789", sign) != std::string::npos) {
    error = fmt::format("--periods '{}' is not a whole number (expected 1 .. {})", text, session::kMaxPeriods);
    return false;
  }
  if (text[0] == '-') return out_of_range();  // -0 included: 0 is out of range too
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data() + sign, text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size() || value < 1 || value > session::kMaxPeriods) {
    return out_of_range();
  }
  periods = value;
  return true;
}

bool parse_max_time(const std::string& text, double& seconds, std::string& error) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  const bool number = ec == std::errc{} && end == text.data() + text.size() && std::isfinite(value);
  if (!number && ec != std::errc::result_out_of_range) {
    error = fmt::format("--max-time '{}' is not a number of seconds", text);
    return false;
  }
  if (!number || !(value >= kMinMaxTimeS && value <= kMaxMaxTimeS)) {
    error = fmt::format("--max-time {} is out of range (expected {:.6f} .. {:.0f} s)", text, kMinMaxTimeS, kMaxMaxTimeS);
    return false;
  }
  seconds = value;
  return true;
}

// --trace-periods FIRST:COUNT.
bool parse_trace_periods(const std::string& text, trace::Window& window, std::string& error) {
  const auto colon = text.find(':');
  const auto number = [](std::string_view s, std::uint64_t& v) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string_view::npos) return false;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc{} && end == s.data() + s.size();
  };
  std::uint64_t first = 0, count = 0;
  if (colon == std::string::npos || !number(std::string_view(text).substr(0, colon), first) ||
      !number(std::string_view(text).substr(colon + 1), count)) {
    error = fmt::format("--trace-periods '{}' is not FIRST:COUNT (whole numbers, say 1:10)", text);
    return false;
  }
  if (first < 1 || first > session::kMaxPeriods || count < 1 || count > trace::kMaxWindowPeriods) {
    error = fmt::format("--trace-periods {} is out of range (expected FIRST 1 .. {}, COUNT 1 .. {})", text, session::kMaxPeriods,
                        trace::kMaxWindowPeriods);
    return false;
  }
  window = {first, count};
  return true;
}

// What to trace and where: the files of one run.
struct TraceRequest {
  std::string json, vcd, svg;  // empty: not asked for (svg: run's timeline; compare --svg is the comparison)
  bool keep = false;           // keep the timeline for a page (--html)
  trace::Window window;
  bool any() const { return !json.empty() || !vcd.empty() || !svg.empty() || keep; }
};

// compare writes one trace per topology: FILE's stem, "-", the topology's stem, FILE's extension
// (trace.json and farm3.top give trace-farm3.json).
std::string per_topology(const std::string& file, const std::string& topology) {
  if (file.empty()) return file;
  const std::filesystem::path f(file);
  std::filesystem::path out = f.parent_path() / (f.stem().string() + "-" + std::filesystem::path(topology).stem().string());
  out += f.extension();
  return out.string();
}

// Runs one scenario to its report: with a progress line on stderr if asked, with the traces the
// request names (written even when the emulation fails: a deadlock's timeline is the one worth
// seeing), and `done` seeing the session after a successful run (the CSV's last rows). The
// timeline and the outcome go to `traced` when the request keeps them.
report::RunSummary run_scenario(const session::Registry& registry, session::Scenario scenario, const TraceRequest& request,
                                bool progress, std::string& write_error, app::TracedRun* traced = nullptr,
                                const std::function<void(const session::Session&)>& done = {}) {
  std::unique_ptr<trace::Recorder> recorder;
  if (request.any()) {
    recorder = std::make_unique<trace::Recorder>(request.window);
    scenario.probe = recorder.get();
  }
  const std::string topology = scenario.topology.file;
  session::Session session(registry, scenario);
  if (recorder) recorder->set_layout(trace::layout_of(session.network()));
  const auto write = [&](const report::RunSummary* summary, const std::string& failure) {
    if (!recorder) return;
    // The deadline is the period the program keeps (whole timer ticks), as the report judges it.
    app::TracedRun run{topology, recorder->finish(session.network().kernel().now()), session.record().period,
                       summary ? std::optional(*summary) : std::nullopt, failure};
    const trace::Timeline& t = run.timeline;
    const auto svg = [&](const trace::Timeline&) { return app::timeline_picture(run).file(); };
    const std::pair<const std::string&, std::function<std::string(const trace::Timeline&)>> files[] = {
        {request.json, &trace::chrome_trace}, {request.vcd, &trace::vcd}, {request.svg, svg}};
    for (const auto& [file, text] : files) {
      if (file.empty() || !write_error.empty()) continue;
      if (!trace::write_file(file, text(t), write_error)) break;
      if (t.dropped != 0) {
        fmt::print(stderr, "t800emu: warning: {} stops at {} events ({} left out); trace fewer periods (--trace-periods)\n", file,
                   trace::kDefaultMaxEvents, t.dropped);
      }
    }
    if (traced && request.keep) *traced = std::move(run);
  };
  try {
    report::RunSummary summary = run_with_progress(session, progress);
    if (done) done(session);
    write(&summary, {});
    return summary;
  } catch (const session::EmulationError& e) {
    write(nullptr, e.what());
    throw;
  }
}

// Every error the command line itself reports starts so, whoever found it (README.md, docs/reliability.md).
void print_error(const std::string& message) { fmt::print(stderr, "t800emu: error: {}\n", message); }

std::string cost_table_json() {
  nlohmann::ordered_json j;
  auto& instructions = j["instructions"] = nlohmann::ordered_json::array();
  for (const auto& i : t800::kInstructions) {
    instructions.push_back({{"name", i.name}, {"cycles", i.cycles}, {"code_bytes", i.code_bytes}, {"data_words", i.data_words},
                            {"source", i.source}, {"confidence", std::string(1, i.confidence)}});
  }
  auto& facts = j["facts"] = nlohmann::ordered_json::array();
  for (const auto& f : t800::kFacts) {
    facts.push_back({{"name", f.name}, {"value", f.value}, {"unit", f.unit}, {"source", f.source},
                     {"confidence", std::string(1, f.confidence)}});
  }
  return j.dump(2) + "\n";
}

std::string cost_table_text() {
  std::string out = "instruction            cycles  bytes  source (confidence)\n";
  for (const auto& i : t800::kInstructions) {
    out += fmt::format("{:<22} {:>6}  {:>5}  {} ({})\n", i.name, i.cycles, i.code_bytes, i.source, i.confidence);
  }
  out += "\nfact                                          value  unit            source (confidence)\n";
  for (const auto& f : t800::kFacts) {
    out += fmt::format("{:<45} {:>6}  {:<15} {} ({})\n", f.name, f.value, f.unit, f.source, f.confidence);
  }
  return out;
}

std::string parameter_row(const program::ParameterSpec& p) {
  std::string def = !p.default_shown.empty() ? p.default_shown
                    : p.default_value + (p.unit.empty() || p.kind == program::ParameterSpec::Kind::choice || p.kind == program::ParameterSpec::Kind::text ? "" : " " + p.unit);
  return fmt::format("    {:<14} {:<26} default {:<12} {}\n", p.name, p.range_text(), def, p.doc);
}

nlohmann::ordered_json parameters_json(const std::vector<program::ParameterSpec>& specs) {
  auto out = nlohmann::ordered_json::array();
  for (const auto& p : specs) {
    nlohmann::ordered_json o;
    o["name"] = p.name;
    o["kind"] = p.kind == program::ParameterSpec::Kind::number ? "number"
                : p.kind == program::ParameterSpec::Kind::count  ? "count"
                : p.kind == program::ParameterSpec::Kind::text   ? "text"
                                                                 : "choice";
    o["unit"] = p.unit;
    if (p.kind == program::ParameterSpec::Kind::choice) o["choices"] = p.choices;
    else if (p.kind != program::ParameterSpec::Kind::text) {
      o["minimum"] = p.minimum;
      o["maximum"] = p.maximum;
    }
    o["default"] = p.default_value;
    if (!p.default_shown.empty()) o["default_is"] = p.default_shown;
    o["doc"] = p.doc;
    out.push_back(o);
  }
  return out;
}

std::string kernels_text(const session::Registry& registry, bool json) {
  if (json) {
    nlohmann::ordered_json j;
    auto& programs = j["programs"] = nlohmann::ordered_json::array();
    for (const auto& p : registry.programs()) {
      auto params = session::session_parameters(p.periodic);
      params.insert(params.end(), p.parameters.begin(), p.parameters.end());
      programs.push_back({{"name", p.name}, {"doc", p.doc}, {"uses_controller", p.uses_controller}, {"parameters", parameters_json(params)}});
    }
    auto& controllers = j["controllers"] = nlohmann::ordered_json::array();
    for (const auto& c : registry.controllers()) {
      controllers.push_back({{"name", c->name()}, {"doc", c->doc()}, {"parameters", parameters_json(c->parameters())}});
    }
    return j.dump(2) + "\n";
  }
  std::string out = "programs (PROGRAM name; PARAM controller picks the controller of those that run one)\n";
  for (const auto& p : registry.programs()) {
    out += fmt::format("  {}: {}{}\n", p.name, p.doc, p.uses_controller ? " [runs a controller]" : "");
    auto params = session::session_parameters(p.periodic);
    params.insert(params.end(), p.parameters.begin(), p.parameters.end());
    for (const auto& q : params) out += parameter_row(q);
  }
  out += "\ncontrollers (PARAM controller = NAME)\n";
  for (const auto& c : registry.controllers()) {
    out += fmt::format("  {}: {}\n", c->name(), c->doc());
    for (const auto& q : c->parameters()) out += parameter_row(q);
  }
  return out;
}

}  // namespace

// Ctrl-C while serving: the flag is looked at between periods and while waiting for a client.
std::atomic<bool> g_stop{false};
extern "C" void on_interrupt(int) { g_stop.store(true); }

// `serve` and `plant`: the two ends of the host link (tools/app/serve_command.hpp).
int host_command(const std::string& command, const po::variables_map& vm, const std::vector<std::string>& words,
                 const session::Registry& registry, const std::vector<program::ParameterSetting>& settings, bool json) {
  if (words.size() > 1) {
    print_error(fmt::format("{} takes one topology file, got {}", command, words.size()));
    return kUsageError;
  }
  for (const char* option : {"trace", "vcd", "svg", "html", "trace-periods", "csv", "brief", "output"}) {
    if (vm.count(option)) {
      print_error(fmt::format("--{} is not an option of {}", option, command));
      return kUsageError;
    }
  }
  const char* address_option = command == "serve" ? "listen" : "connect";
  if (!vm.count(address_option)) {
    print_error(fmt::format("{} needs --{} {}", command, address_option, command == "serve" ? "[ADDRESS:]PORT" : "ADDRESS:PORT"));
    return kUsageError;
  }
  try {
    net::Topology topology = words.empty() ? net::parse_topology(app::default_topology_text(), app::kDefaultTopologyName)
                                           : net::load_topology(words[0]);
    const session::Scenario scenario{std::move(topology), settings};
    const host::Endpoint endpoint = host::Endpoint::parse(vm[address_option].as<std::string>());
    if (command == "plant") return app::plant(registry, scenario, app::PlantOptions{endpoint});
    app::ServeOptions options;
    options.listen = endpoint;
    options.json = json;
    options.stop_on_fault = vm.count("stop-on-fault") > 0;
    if (vm.count("pacing")) options.pacing = host::pacing_from(vm["pacing"].as<std::string>());
    if (vm.count("clients")) {
      const std::string text = vm["clients"].as<std::string>();
      std::uint64_t n = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
      if (text.empty() || ec != std::errc{} || end != text.data() + text.size() || n > 1'000'000'000) {
        print_error(fmt::format("--clients '{}' is not a count (0 .. 1000000000; 0: until Ctrl-C)", text));
        return kUsageError;
      }
      options.clients = n;
    }
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    std::signal(SIGPIPE, SIG_IGN);  // a plant that went away is an error on the socket, not the end of the server
    return app::serve(registry, scenario, options, g_stop);
  } catch (const net::TopologyError& e) {
    if (e.where().file == kCommandLine) print_error(e.message());
    else fmt::print(stderr, "{}\n", e.what());
    return kUsageError;
  } catch (const std::invalid_argument& e) {  // --listen, --connect, --pacing
    print_error(e.what());
    return kUsageError;
  }
}

int main(int argc, char** argv) {
  // `check` has its own arguments (docs/occam.md); it takes none of the emulation options.
  if (argc >= 2 && std::string_view(argv[1]) == "check") return app::check_command(argc - 2, argv + 2);
  // `run FILE.occ` runs an occam 2 program, with its own options (docs/occam.md, "Running").
  if (argc >= 3 && std::string_view(argv[1]) == "run" && app::is_occam_file(argv[2])) return app::occam_run_command(argc - 2, argv + 2);
  po::options_description opts("Options");
  opts.add_options()
      ("help,h", "show this help")
      ("version", "print the version")
      ("periods", po::value<std::string>(), "control periods to emulate (default: the topology's PARAM periods, else 1000)")
      ("precision", po::value<std::string>(), "REAL32 or REAL64")
      ("trig", po::value<std::string>(), "once (trigonometric values once, in level 1) or where-written")
      ("parameters", po::value<std::string>(), "VAL (robot parameters are constants) or variables")
      ("param", po::value<std::vector<std::string>>(), "NAME=VALUE: set a program or controller parameter (repeatable)")
      ("format", po::value<std::string>()->default_value("text"), "text or json (graph: also dot)")
      ("listen", po::value<std::string>(), "serve: [ADDRESS:]PORT to listen on (a port alone: 127.0.0.1; port 0: any free one, logged)")
      ("connect", po::value<std::string>(), "plant: ADDRESS:PORT of the serving emulator")
      ("pacing", po::value<std::string>(), "serve: lockstep (as fast as the plant answers, the default) or realtime (emulated time held to the host's clock)")
      ("clients", po::value<std::string>(), "serve: runs to serve before exiting (default 1; 0: until Ctrl-C)")
      ("stop-on-fault", "serve: exit 1 at the first run that fails, instead of serving the next client")
      ("output,o", po::value<std::string>(), "write the report to this file (whole or not at all)")
      ("max-time", po::value<std::string>(), "stop the emulation at this many emulated seconds")
      ("csv", po::value<std::string>(), "run: write one row a period to this CSV file (whole or not at all); plan: one row a case")
      ("json", po::value<std::string>(), "plan: write every case, ranked, to this JSON file (whole or not at all)")
      ("jobs,j", po::value<std::string>(), "plan: cases run at once (default: every core)")
      ("top", po::value<std::string>(), "plan: the best cases the table shows (default 10)")
      ("brief", "run: the summary without a line per processor and per link (for large networks)")
      ("trace", po::value<std::string>(), "write a Chrome trace-event JSON timeline (Perfetto, chrome://tracing) to this file; compare: one per topology, FILE-TOPOLOGY.json")
      ("vcd", po::value<std::string>(), "write a Value Change Dump (GTKWave) of every link wire at bit level and each processor's process to this file")
      ("svg", po::value<std::string>(), "run: draw the timeline of the traced periods as SVG to this file; compare: draw latency per topology against the deadline and the communication share")
      ("html", po::value<std::string>(), "write one self-contained page with the report and the pictures (compare: the comparison and each topology's timeline)")
      ("robot", po::value<std::string>(), "eval: the robot (paper, twolink, cicese, slotine-li, puma560)")
      ("kernel", po::value<std::string>(), "eval: the inverse dynamics kernel (newton-euler, the default; closed-form)")
      ("q", po::value<std::string>(), "eval: joint positions, rad, comma-separated")
      ("qd", po::value<std::string>(), "eval: joint velocities, rad/s")
      ("qdd", po::value<std::string>(), "eval: joint accelerations, rad/s^2")
      ("call", po::value<std::string>(), "costs: the maths library routine to cost (SIN, COS, DSIN, DCOS, ATAN, EXP, ...: `t800emu costs` lists them); needs --arg")
      ("arg", po::value<std::string>(), "costs: the argument of --call, a finite number (radians for SIN and COS); X,Y for a routine of two (ATAN2, POWER, SCALEB: X,N)")
      ("trace-periods", po::value<std::string>(), "FIRST:COUNT, the periods --trace, --vcd and the timelines cover (default 1:10; 1:1 when only --svg or --html asks)");
  po::options_description hidden;
  hidden.add_options()("words", po::value<std::vector<std::string>>(), "command and topology");
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add("words", -1);

  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    fmt::print(stderr, "t800emu: error: {}\n(try t800emu --help)\n", e.what());
    return kUsageError;
  }
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts << "\nExit codes: 0 success, 1 emulation error (deadlock, failure, time bound), 2 usage or input error,\n"
                 "3 internal error.\n";
    return kOk;
  }
  if (vm.count("version")) {
    fmt::print("t800emu {}\n", T800EMU_VERSION);
    return kOk;
  }

  std::vector<std::string> words;
  if (vm.count("words")) words = vm["words"].as<std::vector<std::string>>();
  std::string command = "run";
  if (!words.empty() && (words[0] == "run" || words[0] == "costs" || words[0] == "compare" || words[0] == "graph" ||
                         words[0] == "kernels" || words[0] == "eval" || words[0] == "plan" || words[0] == "serve" ||
                         words[0] == "plant")) {
    command = words[0];
    words.erase(words.begin());
  } else if (words.size() > 1) {  // "t800emu FILE" runs FILE; two words start with a command
    print_error(fmt::format("unknown command '{}' (expected run, compare, graph, kernels, costs, eval, plan, serve, plant or check)", words[0]));
    return kUsageError;
  }
  if (command == "plan") {
    for (const auto& [option, value] : vm) {
      if (option != "words" && option != "jobs" && option != "csv" && option != "json" && option != "top" &&
          !(option == "format" && value.defaulted())) {
        print_error(fmt::format("--{} is not an option of plan (it takes --jobs, --csv, --json and --top)", option));
        return kUsageError;
      }
    }
    if (words.size() != 1) {
      print_error(fmt::format("plan takes one sweep file, got {}", words.size()));
      return kUsageError;
    }
    app::PlanRequest request{words[0], std::nullopt, vm.count("csv") ? vm["csv"].as<std::string>() : "",
                             vm.count("json") ? vm["json"].as<std::string>() : "", 10};
    const auto whole = [](const std::string& text, std::uint64_t lo, std::uint64_t hi, std::uint64_t& v) {
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      return ec == std::errc{} && end == text.data() + text.size() && v >= lo && v <= hi;
    };
    std::uint64_t n = 0;
    if (vm.count("jobs")) {
      if (!whole(vm["jobs"].as<std::string>(), 1, 1024, n)) {
        print_error(fmt::format("--jobs '{}' is not a number of threads (expected 1 .. 1024)", vm["jobs"].as<std::string>()));
        return kUsageError;
      }
      request.jobs = static_cast<unsigned>(n);
    }
    if (vm.count("top")) {
      if (!whole(vm["top"].as<std::string>(), 1, 1'000'000, n)) {
        print_error(fmt::format("--top '{}' is not a number of cases (expected 1 .. 1000000)", vm["top"].as<std::string>()));
        return kUsageError;
      }
      request.top = n;
    }
    return app::plan_command(request);
  }
  for (const char* option : {"jobs", "json", "top"}) {
    if (vm.count(option)) {
      print_error(fmt::format("--{} is an option of plan, not of {}", option, command));
      return kUsageError;
    }
  }
  const std::string format = vm["format"].as<std::string>();
  if (format != "text" && format != "json" && !(command == "graph" && format == "dot")) {
    print_error(fmt::format("--format '{}' is not known (expected text or json{})", format, command == "graph" ? " or dot" : ""));
    return kUsageError;
  }
  for (const char* option : {"call", "arg"}) {
    if (vm.count(option) && command != "costs") {
      print_error(fmt::format("--{} is an option of costs, not of {}", option, command));
      return kUsageError;
    }
  }
  for (const char* option : {"listen", "pacing", "clients", "stop-on-fault"}) {
    if (vm.count(option) && command != "serve") {
      print_error(fmt::format("--{} is an option of serve, not of {}", option, command));
      return kUsageError;
    }
  }
  if (vm.count("connect") && command != "plant") {
    print_error(fmt::format("--connect is an option of plant, not of {}", command));
    return kUsageError;
  }
  for (const char* option : {"csv", "brief"}) {
    if (vm.count(option) && command != "run") {
      print_error(fmt::format("--{} is an option of run, not of {}", option, command));
      return kUsageError;
    }
  }
  for (const char* option : {"robot", "kernel", "q", "qd", "qdd"}) {
    if (vm.count(option) && command != "eval") {
      print_error(fmt::format("--{} is an option of eval, not of {}", option, command));
      return kUsageError;
    }
  }
  // eval evaluates one kernel: no emulation, trace or picture option applies.
  for (const char* option : {"periods", "trig", "parameters", "param", "max-time", "trace", "vcd", "svg", "html", "trace-periods"}) {
    if (vm.count(option) && command == "eval") {
      print_error(fmt::format("--{} is not an option of eval (it takes --robot, --kernel, --q, --qd, --qdd, --precision, --format and --output)", option));
      return kUsageError;
    }
  }
  // costs and kernels print tables that no emulation option changes: an option they would ignore
  // is refused, so that the user does not believe it took effect.
  for (const char* option : {"periods", "precision", "trig", "parameters", "param", "max-time"}) {
    if (vm.count(option) && (command == "costs" || command == "kernels")) {
      print_error(fmt::format("--{} is not an option of {} (it takes --format{})", option, command,
                              command == "costs" ? ", --output, --call and --arg" : " and --output"));
      return kUsageError;
    }
  }
  // The report's file is created before any work, so a missing folder costs no emulation; it is
  // renamed into place only when the report is whole (the destructor drops it on every error).
  app::AtomicFile output;
  if (vm.count("output")) {
    std::string error;
    if (!output.open(vm["output"].as<std::string>(), error)) {
      print_error(error);
      return kUsageError;
    }
  }
  session::Registry registry;
  kernels::register_shipped(registry);
  occam2run::register_occam_program(registry);

  if ((command == "costs" || command == "kernels" || command == "graph") &&
      (vm.count("trace") || vm.count("vcd") || vm.count("trace-periods") || vm.count("svg") || vm.count("html"))) {
    print_error(fmt::format("--trace, --vcd, --svg, --html and --trace-periods apply to run and compare, not {}", command));
    return kUsageError;
  }
  std::string text;
  if (command == "costs") {
    if (!words.empty()) {
      print_error("costs takes no arguments");
      return kUsageError;
    }
    if (vm.count("call") || vm.count("arg")) {
      const app::CallRequest request{vm.count("call") ? std::optional(vm["call"].as<std::string>()) : std::nullopt,
                                     vm.count("arg") ? std::optional(vm["arg"].as<std::string>()) : std::nullopt};
      std::string error;
      if (!app::call_cost_text(request, format == "json", text, error)) {
        print_error(error);
        return kUsageError;
      }
    } else {
      text = format == "json" ? cost_table_json() : cost_table_text();
    }
  } else if (command == "kernels") {
    if (!words.empty()) {
      print_error("kernels takes no arguments");
      return kUsageError;
    }
    text = kernels_text(registry, format == "json");
  } else if (command == "eval") {
    std::string error;
    if (!words.empty()) {
      print_error("eval takes no topology file: give the state with --robot, --q, --qd and --qdd");
      return kUsageError;
    }
    const auto given = [&](const char* option) { return vm.count(option) ? std::optional(vm[option].as<std::string>()) : std::nullopt; };
    const app::EvalRequest request{given("robot").value_or("paper"), given("kernel").value_or("newton-euler"),
                                   given("precision").value_or("REAL32"), {given("q"), given("qd"), given("qdd")}};
    if (!app::eval_text(request, format == "json", text, error)) {
      print_error(error);
      return kUsageError;
    }
  } else {
    if ((command == "run" || command == "graph") && words.size() > 1) {
      if (command == "graph") {
        print_error(fmt::format("graph takes one topology file, got {}", words.size()));
        return kUsageError;
      }
      print_error(fmt::format("run takes one topology file, got {} (to set several side by side: t800emu compare)", words.size()));
      return kUsageError;
    }
    if (command == "compare" && words.size() < 2) {
      print_error(fmt::format("compare takes two or more topology files, got {}", words.size()));
      return kUsageError;
    }
    std::vector<program::ParameterSetting> settings;
    const auto set = [&settings](const std::string& name, const std::string& value) {
      settings.push_back({name, value, {kCommandLine}, {kCommandLine}});
    };
    std::string error;
    if (vm.count("periods")) {
      std::uint64_t periods = 0;
      if (!parse_periods(vm["periods"].as<std::string>(), periods, error)) {
        print_error(error);
        return kUsageError;
      }
      set("periods", std::to_string(periods));
    }
    if (vm.count("precision")) set("precision", vm["precision"].as<std::string>());
    if (vm.count("trig")) set("trig", vm["trig"].as<std::string>());
    if (vm.count("parameters")) set("parameters", vm["parameters"].as<std::string>());
    if (vm.count("max-time")) {
      double seconds = 0;
      if (!parse_max_time(vm["max-time"].as<std::string>(), seconds, error)) {
        print_error(error);
        return kUsageError;
      }
      set("max.time.s", vm["max-time"].as<std::string>());
    }
    if (vm.count("param")) {
      for (const auto& p : vm["param"].as<std::vector<std::string>>()) {
        const auto eq = p.find('=');
        if (eq == std::string::npos || eq == 0) {
          print_error(fmt::format("--param '{}' is not NAME=VALUE", p));
          return kUsageError;
        }
        set(p.substr(0, eq), p.substr(eq + 1));
      }
    }
    if (command == "serve" || command == "plant") return host_command(command, vm, words, registry, settings, format == "json");
    TraceRequest traces;
    if (vm.count("trace")) traces.json = vm["trace"].as<std::string>();
    if (vm.count("vcd")) traces.vcd = vm["vcd"].as<std::string>();
    // The pictures: run --svg draws the traced timeline, compare --svg the comparison; --html a page.
    const std::string svg_file = vm.count("svg") ? vm["svg"].as<std::string>() : "";
    const std::string html_file = vm.count("html") ? vm["html"].as<std::string>() : "";
    if (command == "run") traces.svg = svg_file;
    traces.keep = !html_file.empty();
    // A timeline to look at reads best one period wide; files for viewers that zoom get ten.
    if (traces.json.empty() && traces.vcd.empty()) traces.window = {1, 1};
    if (vm.count("trace-periods")) {
      if (!traces.any()) {
        print_error(fmt::format("--trace-periods needs --trace, --vcd{}", command == "run" ? ", --svg or --html" : " or --html"));
        return kUsageError;
      }
      if (!parse_trace_periods(vm["trace-periods"].as<std::string>(), traces.window, error)) {
        print_error(error);
        return kUsageError;
      }
    }
    // Files the traces go to, per topology; checked before anything is emulated.
    std::vector<TraceRequest> trace_files;
    if (command == "compare") {
      for (const auto& w : words) {
        TraceRequest r = traces;
        r.json = per_topology(traces.json, w);
        r.vcd = per_topology(traces.vcd, w);
        r.svg.clear();
        for (const auto& other : trace_files) {
          if ((!r.json.empty() && r.json == other.json) || (!r.vcd.empty() && r.vcd == other.vcd)) {
            fmt::print(stderr, "t800emu: error: two topologies named {} would write the same trace {}\n",
                       std::filesystem::path(w).stem().string(), r.json.empty() ? r.vcd : r.json);
            return kUsageError;
          }
        }
        trace_files.push_back(r);
      }
    } else {
      trace_files.push_back(traces);
    }
    std::vector<std::string> files = {svg_file, html_file};
    for (const auto& r : trace_files) files.insert(files.end(), {r.json, r.vcd});
    for (const auto& file : files) {
      if (file.empty()) continue;
      if (const std::string problem = trace::folder_problem(file); !problem.empty()) {
        print_error(problem);
        return kUsageError;
      }
    }
    app::TracedRun traced_run;                 // run --html
    std::vector<app::TracedRun> traced_runs;   // compare --html, one per topology
    std::string trace_error;
    std::string current;  // the topology being emulated, for messages
    try {
      if (command == "compare") {
        // Every file is read and checked before any is emulated: input errors cost no time.
        std::vector<net::Topology> topologies;
        for (const auto& w : words) topologies.push_back(net::load_topology(w));
        std::vector<report::RunSummary> runs;
        for (std::size_t i = 0; i < topologies.size(); ++i) {
          current = topologies[i].file;
          traced_runs.emplace_back();
          runs.push_back(run_scenario(registry, session::Scenario{std::move(topologies[i]), settings}, trace_files[i], false,
                                      trace_error, &traced_runs.back()));
        }
        const auto compared = report::compare(std::move(runs));
        text = format == "json" ? report::format_comparison_json(compared) : report::format_comparison_text(compared);
        if (!svg_file.empty() && trace_error.empty()) trace::write_file(svg_file, picture::comparison_svg(compared).file(), trace_error);
        if (!html_file.empty() && trace_error.empty()) trace::write_file(html_file, app::compare_page(compared, traced_runs), trace_error);
      } else {
        net::Topology topology = words.empty() ? net::parse_topology(app::default_topology_text(), app::kDefaultTopologyName)
                                               : net::load_topology(words[0]);
        session::Scenario scenario{std::move(topology), settings};
        if (command == "graph") {
          const auto g = session::graph(registry, scenario);
          text = program::format_graph(g.shape, g.graph,
                                       format == "json"  ? program::GraphFormat::json
                                       : format == "dot" ? program::GraphFormat::dot
                                                         : program::GraphFormat::text,
                                       g.grade);
        } else {
          // The CSV's file is created before the run, so a missing folder costs no emulation.
          app::AtomicFile csv_file;
          app::PeriodCsv csv(csv_file);
          if (vm.count("csv")) {
            if (!csv_file.open(vm["csv"].as<std::string>(), error)) {
              print_error(error);
              return kUsageError;
            }
            scenario.period_observer = &csv;
          }
          const report::RunSummary summary =
              run_scenario(registry, scenario, trace_files.front(), isatty(STDERR_FILENO) == 1, trace_error, &traced_run,
                           [&](const session::Session& run) {
                             if (vm.count("csv")) csv.finish(run.record());
                           });
          if (vm.count("csv") && !csv_file.commit(error)) {
            print_error(error);
            return kUsageError;
          }
          const auto detail = vm.count("brief") ? report::Detail::brief : report::Detail::full;
          text = format == "json" ? report::format_json(summary, detail) : report::format_text(summary, detail);
          if (!html_file.empty() && trace_error.empty()) trace::write_file(html_file, app::run_page(traced_run), trace_error);
        }
      }
    } catch (const net::TopologyError& e) {
      // A value given on the command line (--precision, --param) has no file to name.
      if (e.where().file == kCommandLine) print_error(e.message());
      else fmt::print(stderr, "{}\n", e.what());
      return kUsageError;
    } catch (const session::EmulationError& e) {
      // A failed run's page shows why and the timeline up to it; a failed compare has no comparison.
      if (command == "run" && !html_file.empty() && trace_error.empty()) {
        trace::write_file(html_file, app::run_page(traced_run), trace_error);
      }
      if (!trace_error.empty()) print_error(trace_error);
      std::string_view message = e.what();  // may end with the list of blocked processes
      while (!message.empty() && message.back() == '\n') message.remove_suffix(1);
      if (command == "compare") fmt::print(stderr, "t800emu: {}: {}\n", current, message);
      else fmt::print(stderr, "t800emu: {}\n", message);
      return kEmulationError;
    } catch (const std::bad_alloc&) {
      print_error("out of memory");
      return kEmulationError;
    } catch (const std::exception& e) {
      fmt::print(stderr, "t800emu: internal error (please report it): {}\n", e.what());
      return kInternalError;
    }
    if (!trace_error.empty()) {
      print_error(trace_error);
      return kUsageError;
    }
  }

  if (vm.count("output")) {
    std::string error;
    output.write(text);
    if (!output.commit(error)) {
      print_error(error);
      return kUsageError;
    }
  } else {
    std::fwrite(text.data(), 1, text.size(), stdout);
  }
  return kOk;
}
