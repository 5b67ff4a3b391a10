// The t800emu binary run as a user runs it (through the shell, popen): its JSON report parsed
// with nlohmann::json, and --output writing the whole report.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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
