#include "tools/app/check_command.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <string>

#include "emulator/occam2/front_end.hpp"

namespace t800emu::app {

int check_command(int argc, char** argv) {
  constexpr int kOk = 0, kUsageError = 2;
  if (argc != 1 || std::string(argv[0]).empty() || argv[0][0] == '-') {
    fmt::print(stderr, "t800emu: error: check takes one occam file (t800emu check FILE.occ), got {}\n",
               argc == 1 ? fmt::format("'{}'", argv[0]) : fmt::format("{} arguments", argc));
    return kUsageError;
  }
  try {
    (void)occam2::compile_file(argv[0]);
  } catch (const occam2::CompileError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kUsageError;
  }
  return kOk;
}

}  // namespace t800emu::app
