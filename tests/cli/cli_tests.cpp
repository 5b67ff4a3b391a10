// The t800emu binary run as a user runs it (through the shell, popen): its JSON report parsed
// with nlohmann::json, and --output writing the whole report.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "emulator/t800/cost_table.hpp"
#include "occam_kernels/controllers/paper_reference.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kBinary = T800EMU_BINARY;
const std::string kSingleTop = std::string(T800EMU_TOPOLOGY_DIR) + "/single.top";

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory for one test case, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "t800emu-cli.XXXXXX").string();
    REQUIRE(mkdtemp(tmpl.data()) != nullptr);
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

struct Result {
  int code = -1;  // exit code, -1 if the process did not exit normally
  std::string out, err;
};

Result run(const std::vector<std::string>& args) {
  const TempDir dir;
  const fs::path err = dir.path / "stderr";
  std::string cmd = quote(kBinary);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " 2>" + quote(err.string());
  Result r;
  FILE* f = popen(cmd.c_str(), "r");
  REQUIRE(f != nullptr);
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) r.out.append(buf, n);
  const int status = pclose(f);
  r.code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  r.err = read_file(err);
  return r;
}

json parse_report(const Result& r) {
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  json j;
  REQUIRE_NOTHROW(j = json::parse(r.out));
  return j;
}

void check_report_keys(const json& j, std::uint64_t periods, const std::string& precision,
                       const std::string& topology) {
  REQUIRE(j.is_object());
  for (const char* key : {"levels", "total_us", "periods", "deadline_misses", "precision", "topology"}) {
    INFO("key " << key);
    CHECK(j.contains(key));
  }
  REQUIRE(j["levels"].is_array());
  REQUIRE(j["levels"].size() == 4);
  double sum = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const json& l = j["levels"][i];
    INFO("level entry " << i << ": " << l.dump());
    REQUIRE(l.is_object());
    CHECK(l["level"] == static_cast<int>(i) + 1);
    REQUIRE(l["emulated_us"].is_number());
    CHECK(l["emulated_us"].get<double>() > 0);
    sum += l["emulated_us"].get<double>();
    REQUIRE(l["paper_us"].is_number());
    CHECK(l["paper_us"].get<double>() == t800emu::kernels::paper::level_us[i]);
  }
  REQUIRE(j["total_us"].is_number());
  CHECK(j["total_us"].get<double>() == Approx(sum));
  REQUIRE(j["periods"].is_number_unsigned());
  CHECK(j["periods"].get<std::uint64_t>() == periods);
  REQUIRE(j["deadline_misses"].is_number_unsigned());
  CHECK(j["deadline_misses"].get<std::uint64_t>() == 0);
  CHECK(j["precision"] == precision);
  CHECK(j["topology"] == topology);
}

}  // namespace

TEST_CASE("CLI --format json: the embedded default's report has the documented keys", "[cli][json]") {
  const json j = parse_report(run({"--periods", "20", "--format", "json"}));
  check_report_keys(j, 20, "REAL32", "single.top (embedded default)");
}

TEST_CASE("CLI --format json: a topology file, REAL64", "[cli][json]") {
  const json j = parse_report(run({"run", kSingleTop, "--periods", "5", "--precision", "REAL64", "--format", "json"}));
  check_report_keys(j, 5, "REAL64", kSingleTop);
}

TEST_CASE("CLI --format json: the periods of the topology file when not overridden", "[cli][json]") {
  const json j = parse_report(run({kSingleTop, "--format", "json"}));
  check_report_keys(j, 1000, "REAL32", kSingleTop);  // PARAM periods = 1000
}

TEST_CASE("CLI --output FILE writes the whole report and nothing to stdout", "[cli][output]") {
  const TempDir dir;
  for (const std::string format : {"text", "json"}) {
    INFO("format " << format);
    const fs::path file = dir.path / ("report." + format);
    const Result to_stdout = run({"--periods", "20", "--format", format});
    REQUIRE(to_stdout.code == 0);
    const Result to_file = run({"--periods", "20", "--format", format, "--output", file.string()});
    INFO("stderr: " << to_file.err);
    CHECK(to_file.code == 0);
    CHECK(to_file.out.empty());
    REQUIRE(fs::exists(file));
    CHECK(read_file(file) == to_stdout.out);
  }
  // only the two reports: no temporary left behind
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"report.json", "report.text"});
}

TEST_CASE("CLI --output replaces a longer existing file entirely", "[cli][output]") {
  const TempDir dir;
  const fs::path file = dir.path / "report.json";
  {
    std::ofstream old(file, std::ios::binary);
    old << std::string(100000, '#');
  }
  const Result r = run({"--periods", "5", "--format", "json", "-o", file.string()});
  REQUIRE(r.code == 0);
  const std::string text = read_file(file);
  CHECK(text == run({"--periods", "5", "--format", "json"}).out);
  CHECK(text.find('#') == std::string::npos);
  CHECK_NOTHROW(json::parse(text));
}

TEST_CASE("CLI --output into a missing directory: exit 2, nothing written", "[cli][output]") {
  const TempDir dir;
  const fs::path file = dir.path / "no" / "such" / "report.txt";
  const Result r = run({"--periods", "5", "--output", file.string()});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.find("report.txt") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path / "no"));
}

TEST_CASE("CLI --output onto a directory: exit 2, the directory untouched, no temporary left", "[cli][output]") {
  const TempDir dir;
  const fs::path target = dir.path / "report";
  fs::create_directory(target);
  const Result r = run({"--periods", "2", "--output", target.string()});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err == "t800emu: error: cannot write " + target.string() + ": Is a directory\n");
  CHECK(fs::is_directory(target));
  CHECK(fs::is_empty(target));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path)) names.push_back(e.path().filename().string());
  CHECK(names == std::vector<std::string>{"report"});
}

TEST_CASE("a run is byte-for-byte reproducible from the command line", "[cli][determinism]") {
  for (const std::string format : {"text", "json"}) {
    const Result a = run({"--periods", "50", "--format", format}), b = run({"--periods", "50", "--format", format});
    REQUIRE(a.code == 0);
    CHECK(a.out == b.out);
  }
}

// boost::program_options used to read "-1" into the unsigned --periods as 2^64 - 1, and the
// user was told "--periods 18446744073709551615 is out of range" for a value they never wrote.
// The value is now read as text, so the message names what was given.
TEST_CASE("CLI --periods -1: exit 2, and the message names -1", "[cli]") {
  const Result r = run({"--periods", "-1"});
  INFO("stderr: " << r.err);
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err == "t800emu: error: --periods -1 is out of range (expected 1 .. 100000000)\n");
}

// --csv: one row a period, agreeing with the report of the same run; the percentiles are
// computed here from the CSV's latencies, independently of the emulator's LatencyDistribution.
namespace {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    REQUIRE(it != header.end());
    return static_cast<std::size_t>(it - header.begin());
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

Csv parse_csv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  REQUIRE(std::getline(in, line));
  csv.header = split(line);
  while (std::getline(in, line)) {
    csv.rows.push_back(split(line));
    REQUIRE(csv.rows.back().size() == csv.header.size());
  }
  return csv;
}

// "140.450000" (us, six decimals) as whole picoseconds, so that sums and comparisons are exact.
std::int64_t us_to_ps(const std::string& text) {
  const auto dot = text.find('.');
  REQUIRE(dot != std::string::npos);
  REQUIRE(text.size() - dot - 1 == 6);
  return std::stoll(text.substr(0, dot)) * 1'000'000 + std::stoll(text.substr(dot + 1));
}

std::string fmt_level(std::size_t l) { return "level_" + std::to_string(l + 1) + "_ticks"; }

// Nearest rank: the smallest value that at least p % of the values do not exceed.
std::int64_t nearest_rank(std::vector<std::int64_t> sorted, int percent) {
  std::sort(sorted.begin(), sorted.end());
  const auto n = static_cast<double>(sorted.size());
  const auto rank = static_cast<std::size_t>(std::ceil(percent / 100.0 * n - 1e-9));
  return sorted[std::max<std::size_t>(rank, 1) - 1];
}

void check_csv_against_report(const std::vector<std::string>& args, std::uint64_t periods) {
  const TempDir dir;
  const fs::path file = dir.path / "periods.csv";
  std::vector<std::string> with_csv = args;
  for (const char* a : {"--format", "json", "--csv"}) with_csv.push_back(a);
  with_csv.push_back(file.string());
  const json j = parse_report(run(with_csv));
  const Csv csv = parse_csv(read_file(file));
  REQUIRE(csv.rows.size() == periods);
  REQUIRE(j["periods"].get<std::uint64_t>() == periods);

  const std::size_t latency = csv.column("latency_us"), met = csv.column("deadline_met"), start = csv.column("start_us");
  std::vector<std::int64_t> latencies;
  std::int64_t sum = 0;
  std::uint64_t missed = 0;
  std::int64_t previous_start = -1;
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    const auto& row = csv.rows[k];
    CHECK(row[0] == std::to_string(k));
    const std::int64_t ps = us_to_ps(row[latency]);
    latencies.push_back(ps);
    sum += ps;
    CHECK((row[met] == "0" || row[met] == "1"));
    if (row[met] == "0") ++missed;
    CHECK((ps > static_cast<std::int64_t>(j["period_us"].get<double>() * 1e6)) == (row[met] == "0"));
    const std::int64_t s = us_to_ps(row[start]);
    CHECK(s > previous_start);  // one row a period, in order
    previous_start = s;
  }
  const auto [lo, hi] = std::minmax_element(latencies.begin(), latencies.end());
  CHECK(j["latency_us"].get<double>() == Approx(*hi / 1e6).epsilon(1e-12));
  CHECK(j["latency_max_us"].get<double>() == Approx(*hi / 1e6).epsilon(1e-12));
  CHECK(j["latency_min_us"].get<double>() == Approx(*lo / 1e6).epsilon(1e-12));
  CHECK(j["latency_jitter_us"].get<double>() == Approx((*hi - *lo) / 1e6).margin(1e-9));
  CHECK(j["latency_mean_us"].get<double>() == Approx(static_cast<double>(sum) / 1e6 / static_cast<double>(periods)).epsilon(1e-12));
  CHECK(j["latency_p50_us"].get<double>() == Approx(nearest_rank(latencies, 50) / 1e6).epsilon(1e-12));
  CHECK(j["latency_p99_us"].get<double>() == Approx(nearest_rank(latencies, 99) / 1e6).epsilon(1e-12));
  CHECK(j["latency_resolution_ps"] == 1);
  CHECK(j["deadline_misses"].get<std::uint64_t>() == missed);

  // Per level: the ticks' range and mean are those of the report's level table.
  REQUIRE(j["levels"].size() == 4);
  for (std::size_t l = 0; l < 4; ++l) {
    CAPTURE(l);
    const std::size_t c = csv.column(fmt_level(l));
    std::uint64_t tick_sum = 0, tick_min = UINT64_MAX, tick_max = 0;
    for (const auto& row : csv.rows) {
      const std::uint64_t t = std::stoull(row[c]);
      tick_sum += t;
      tick_min = std::min(tick_min, t);
      tick_max = std::max(tick_max, t);
    }
    CHECK(j["levels"][l]["ticks_min"].get<std::uint64_t>() == tick_min);
    CHECK(j["levels"][l]["ticks_max"].get<std::uint64_t>() == tick_max);
    // Timer 0 ticks are microseconds.
    CHECK(j["levels"][l]["emulated_us"].get<double>() == Approx(static_cast<double>(tick_sum) / static_cast<double>(periods)));
  }
  // The last row's outputs are the report's last torques.
  const auto& last = csv.rows.back();
  CHECK(std::stod(last[csv.column("tau1")]) == j["torques"][0].get<double>());
  CHECK(std::stod(last[csv.column("tau2")]) == j["torques"][1].get<double>());
}

}  // namespace

TEST_CASE("CLI --csv: one row a period, and the report's latencies, deadlines and levels agree with it", "[cli][csv]") {
  SECTION("the case study") { check_csv_against_report({"--periods", "200"}, 200); }
  // A pipeline's first stage reads its level several periods before the last stage ends one.
  SECTION("a pipeline kept behind its period (latencies vary, every deadline missed)") {
    check_csv_against_report({"run", std::string(T800EMU_TOPOLOGY_DIR) + "/pipeline4.top", "--periods", "300", "--param", "period.us=150"}, 300);
  }
  SECTION("a farm") { check_csv_against_report({"run", std::string(T800EMU_TOPOLOGY_DIR) + "/farm3.top", "--periods", "50"}, 50); }
}

TEST_CASE("CLI --csv: the header names every column, and the same run writes the same bytes", "[cli][csv]") {
  const TempDir dir;
  const fs::path a = dir.path / "a.csv", b = dir.path / "b.csv";
  REQUIRE(run({"--periods", "30", "--csv", a.string()}).code == 0);
  REQUIRE(run({"--periods", "30", "--csv", b.string()}).code == 0);
  const std::string text = read_file(a);
  CHECK(text == read_file(b));
  CHECK(text.substr(0, text.find('\n')) ==
        "period,start_us,latency_us,level_1_ticks,level_2_ticks,level_3_ticks,level_4_ticks,deadline_met,tau1,tau2");
  // The case study's first sample is taken one period after the timer is first read (at 1 us):
  // the level ticks and latency are those of README's table (104, 19, 10, 4; 140.450 us).
  CHECK(text.find("\n0,1001.000000,140.450000,104,19,10,4,1,") != std::string::npos);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"a.csv", "b.csv"});  // no temporary left
}

TEST_CASE("CLI --csv into a missing folder: exit 2 naming the reason, before any emulation", "[cli][csv]") {
  const TempDir dir;
  const fs::path file = dir.path / "no" / "periods.csv";
  const Result r = run({"--periods", "5", "--csv", file.string()});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err == "t800emu: error: cannot write " + file.string() + ": no folder " + (dir.path / "no").string() + "\n");
  CHECK_FALSE(fs::exists(dir.path / "no"));
}

TEST_CASE("CLI --csv of a run that fails: exit 1 and no file, nor a temporary", "[cli][csv]") {
  const TempDir dir;
  const fs::path file = dir.path / "periods.csv";
  const Result r = run({"--periods", "1000", "--max-time", "0.5", "--csv", file.string()});
  CHECK(r.code == 1);
  CHECK(fs::is_empty(dir.path));
}

TEST_CASE("CLI --csv and --brief are options of run only", "[cli][csv]") {
  const Result r = run({"compare", kSingleTop, kSingleTop, "--brief"});
  CHECK(r.code == 2);
  CHECK(r.err == "t800emu: error: --brief is an option of run, not of compare\n");
}

TEST_CASE("CLI --brief: the summary without a line per processor or per link", "[cli][brief]") {
  const std::string farm = std::string(T800EMU_TOPOLOGY_DIR) + "/farm7.top";
  const Result full = run({"run", farm, "--periods", "20"});
  const Result brief = run({"run", farm, "--periods", "20", "--brief"});
  REQUIRE(full.code == 0);
  REQUIRE(brief.code == 0);
  const auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  };
  const auto starts = [](const std::string& l, const char* prefix) { return l.rfind(prefix, 0) == 0; };
  std::size_t full_per_item = 0;
  std::vector<std::string> kept;
  for (const auto& l : lines(full.out)) {
    if (starts(l, "processor ") || starts(l, "link ") || starts(l, "  processor ")) ++full_per_item;
    else kept.push_back(l);
  }
  CHECK(full_per_item == 8 + 8 + 14);  // 8 processors, each twice; 7 bidirectional links, 14 directions
  std::vector<std::string> brief_lines;
  for (const auto& l : lines(brief.out)) {
    CHECK_FALSE((starts(l, "processor ") || starts(l, "link ") || starts(l, "  processor ")));
    if (!starts(l, "processors: ") && !starts(l, "links: ")) brief_lines.push_back(l);
  }
  CHECK(brief_lines == kept);  // everything else is the same
  CHECK(brief.out.find("\nprocessors: 8, busiest ") != std::string::npos);
  CHECK(brief.out.find("\nlinks: 14 directions, busiest ") != std::string::npos);

  const json j = parse_report(run({"run", farm, "--periods", "20", "--brief", "--format", "json"}));
  CHECK_FALSE(j.contains("processors"));
  CHECK_FALSE(j.contains("links"));
  CHECK(j["processor_count"] == 8);
  CHECK(j["link_count"] == 14);
}

// The progress line is for a person at a terminal; a pipe or a file (as here) sees nothing, even
// for a run long enough (more than its first second) to show one.
TEST_CASE("CLI: no progress line when stderr is not a terminal", "[cli][progress]") {
  const Result r = run({"run", std::string(T800EMU_TOPOLOGY_DIR) + "/farm7.top", "--periods", "6000", "--brief"});
  CHECK(r.code == 0);
  CHECK(r.err.empty());
}

TEST_CASE("CLI costs --format json: every instruction and fact of the cost table, -o writes the same", "[cli][costs]") {
  const Result printed = run({"costs", "--format", "json"});
  const json j = parse_report(printed);
  REQUIRE(j["instructions"].size() == t800emu::t800::kInstructions.size());
  REQUIRE(j["facts"].size() == t800emu::t800::kFacts.size());
  for (std::size_t i = 0; i < t800emu::t800::kInstructions.size(); ++i) {
    const auto& want = t800emu::t800::kInstructions[i];
    const json& got = j["instructions"][i];
    CAPTURE(got.dump());
    CHECK(got["name"] == std::string(want.name));
    CHECK(got["cycles"] == want.cycles);
    CHECK(got["code_bytes"] == want.code_bytes);
    CHECK(got["source"] == std::string(want.source));
    CHECK(got["confidence"] == std::string(1, want.confidence));
  }
  for (std::size_t i = 0; i < t800emu::t800::kFacts.size(); ++i) {
    CHECK(j["facts"][i]["name"] == std::string(t800emu::t800::kFacts[i].name));
    CHECK(j["facts"][i]["value"] == t800emu::t800::kFacts[i].value);
  }
  const TempDir dir;
  const fs::path file = dir.path / "costs.json";
  const Result written = run({"costs", "--format", "json", "-o", file.string()});
  CHECK(written.code == 0);
  CHECK(written.out.empty());
  CHECK(read_file(file) == printed.out);
}

TEST_CASE("CLI --output onto a folder named with a trailing slash: exit 2, the reason is that it is a folder", "[cli][output]") {
  const TempDir dir;
  const std::string target = dir.path.string() + "/";
  const Result r = run({"costs", "--output", target});
  CHECK(r.code == 2);
  CHECK(r.err == "t800emu: error: cannot write " + target + ": Is a directory\n");
  CHECK(fs::is_empty(dir.path));
}

TEST_CASE("CLI --output with an empty name: exit 2 saying so, before any emulation", "[cli][output]") {
  const Result r = run({"--max-time", "0.0005", "--output", ""});  // the run alone would end with exit 1
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err == "t800emu: error: cannot write a file with an empty name\n");
}

namespace {
// A copy of single.top with its NODE line replaced.
fs::path single_with_node(const TempDir& dir, const std::string& node_line) {
  std::string text = read_file(kSingleTop);
  const auto at = text.find("NODE cpu : T800 SPEED 20 MEMORY onchip");
  REQUIRE(at != std::string::npos);
  text.replace(at, std::string("NODE cpu : T800 SPEED 20 MEMORY onchip").size(), node_line);
  const fs::path file = dir.path / "variant.top";
  std::ofstream(file) << text;
  return file;
}

bool has_paper_column(const std::vector<std::string>& args) {
  auto text_args = args;
  text_args.insert(text_args.end(), {"--periods", "2"});
  const Result text = run(text_args);
  REQUIRE(text.code == 0);
  const bool in_text = text.out.find("paper") != std::string::npos;
  text_args.insert(text_args.end(), {"--format", "json"});
  const json j = parse_report(run(text_args));
  const bool in_json = j["levels"][0]["paper_us"].is_number() && j["paper_total_us"].is_number();
  CHECK(in_text == in_json);
  return in_text && in_json;
}
}  // namespace

TEST_CASE("the paper column is shown only for a run set up as the paper measured: one T800-20, on-chip RAM", "[cli][paper]") {
  const TempDir dir;
  CHECK(has_paper_column({"run", kSingleTop}));
  CHECK(has_paper_column({"run", kSingleTop, "--precision", "REAL64"}));  // another reading of the same program
  CHECK_FALSE(has_paper_column({"run", single_with_node(dir, "NODE cpu : T800 SPEED 30 MEMORY onchip").string()}));
  CHECK_FALSE(has_paper_column({"run", single_with_node(dir, "NODE cpu : T800 SPEED 20 MEMORY external WAIT 0").string()}));
  CHECK_FALSE(has_paper_column({"run", std::string(T800EMU_TOPOLOGY_DIR) + "/farm3.top"}));
  CHECK_FALSE(has_paper_column({"run", std::string(T800EMU_TOPOLOGY_DIR) + "/pipeline4.top"}));
}

// The memory map of the case study (docs/cost-model.md, "The memory map"), its workspace summed by
// hand: the controller's 32 REAL32 variables (kernels.md), the period loop's next, k, n (3), the
// temporary that holds q1 + q2 for COS (1), COS's frame at the deepest (RWork, XWork, G, N, Odd,
// the saved Iptr, the parameter X: 7), and the scheduler's 5 words below Wptr: 48 words, 192
// bytes. With the code in external memory the on-chip part is 0x70 reserved + 192 = 304 bytes.
TEST_CASE("the report gives each processor's memory map, the case study's workspace is 192 bytes", "[cli][memory]") {
  const TempDir dir;
  const Result r = run({"run", kSingleTop, "--periods", "2", "--format", "json"});
  const json j = parse_report(r);
  REQUIRE(j["processors"].size() == 1);
  const json& cpu = j["processors"][0];
  CHECK(cpu["workspace_bytes"] == 192);
  CHECK(cpu["onchip_capacity"] == 4096);
  CHECK(cpu["onchip_bytes"].get<std::uint64_t>() == 0x70 + 192 + cpu["code_bytes"].get<std::uint64_t>());
  const json split = parse_report(
      run({"run", single_with_node(dir, "NODE cpu : T800 SPEED 20 MEMORY onchip CODE external").string(), "--periods", "2",
           "--format", "json"}));
  CHECK(split["processors"][0]["memory"] == "workspace on-chip, code in external memory, 0 wait states");
  CHECK(split["processors"][0]["onchip_bytes"] == 0x70 + 192);
  CHECK(split["processors"][0]["code_bytes"] == cpu["code_bytes"]);
}

TEST_CASE("a processor whose on-chip memory map exceeds 4 KB is warned about at its NODE line", "[cli][memory]") {
  const TempDir dir;
  // 1000 words of workspace cannot be asked for directly; the PUMA 560's Newton-Euler kernel on one
  // CPU runs more than 4 KB of code (its per-link code is written out for each link).
  const std::string top = std::string(T800EMU_TOPOLOGY_DIR) + "/puma560-single.top";
  const Result r = run({"run", top, "--periods", "2"});
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Matchers::Contains("warning: " + top + ":4:6: node cpu: MEMORY onchip needs"));
  CHECK_THAT(r.out, Catch::Matchers::Contains("more than its 4096 (CODE external puts the code in external memory)"));
  // with the code outside, the workspace alone fits: no warning
  const std::string text = read_file(fs::path(top));
  const auto at = text.find("MEMORY onchip");
  REQUIRE(at != std::string::npos);
  std::string split = text;
  split.replace(at, 13, "MEMORY onchip CODE external");
  const fs::path copy = dir.path / "puma-split.top";
  { std::ofstream(copy) << split; }
  const Result s = run({"run", copy.string(), "--periods", "2"});
  CHECK(s.code == 0);
  CHECK_THAT(s.out, !Catch::Matchers::Contains("MEMORY onchip needs"));
}
