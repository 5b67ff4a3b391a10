// libFuzzer harness for the occam 2 front end (docs/occam.md, "Errors"; docs/reliability.md,
// "Fuzzing"). Any byte string must either check clean or throw CompileError with a message
// that names the file; another exception, a crash, a sanitizer report or a hang is a bug. An
// #INCLUDE in the input looks for files beside "fuzz.occ", in the current folder.
//   cmake --preset fuzz && cmake --build build/fuzz --target occam2_fuzz
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "emulator/occam2/front_end.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const t800emu::occam2::Compilation c = t800emu::occam2::compile_text("fuzz.occ", text);
    // A checked program's names all point at their declarations: the top level's PROCs have one.
    for (const auto& spec : c.program.specs) {
      if (spec->names.empty() && spec->kind != t800emu::occam2::SpecKind::Declaration) __builtin_trap();
    }
  } catch (const t800emu::occam2::CompileError& e) {
    const std::string_view what(e.what());
    // Every message is "file...: error: ...".
    if (what.find(": error: ") == std::string_view::npos) __builtin_trap();
  }
  return 0;
}
