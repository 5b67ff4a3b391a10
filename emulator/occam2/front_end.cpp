#include "emulator/occam2/front_end.hpp"

#include "emulator/occam2/checker.hpp"
#include "emulator/occam2/lexer.hpp"
#include "emulator/occam2/parser.hpp"

namespace t800emu::occam2 {

namespace {
void build(Compilation& c, int root) {
  const std::vector<Line> lines = lex(c.files, root);
  const Diagnostics diagnostics(c.files);
  c.program = parse(lines, diagnostics);
  check(c.program, diagnostics);
}
}  // namespace

Compilation compile_file(const std::string& path) {
  Compilation c;
  build(c, c.files.load(path, Position{}));
  return c;
}

Compilation compile_text(const std::string& path, const std::string& text) {
  Compilation c;
  build(c, c.files.add(path, text));
  return c;
}

}  // namespace t800emu::occam2
