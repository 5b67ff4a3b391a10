#include "emulator/occam2/source.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "emulator/occam2/diagnostics.hpp"

namespace t800emu::occam2 {

namespace {
// A source file larger than this is refused rather than read (bad input never blows memory).
constexpr std::size_t kMaxFileBytes = 16u << 20;
}  // namespace

int FileSet::add(std::string path, std::string text) {
  files_.push_back(std::make_unique<SourceFile>(SourceFile{std::move(path), std::move(text)}));
  return size() - 1;
}

int FileSet::load(const std::string& path, Position from) {
  // The root file's errors name the file; an #INCLUDE's name the directive's position.
  const auto fail = [&](const std::string& why) -> int {
    if (from.file < 0) throw CompileError(ErrorClass::File, from, fmt::format("{}: error: {}", path, why));
    throw CompileError(ErrorClass::File, from, fmt::format("{}: error: #INCLUDE file {}: {}", this->where(from), path, why));
  };
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return fail(fmt::format("cannot open file: {}", std::strerror(errno)));
  if (S_ISDIR(st.st_mode)) return fail("cannot read file: Is a directory");
  // A device or pipe (/dev/zero, /dev/stdin) could be endless: only regular files are read.
  if (!S_ISREG(st.st_mode)) return fail("cannot read file: not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(fmt::format("cannot open file: {}", std::strerror(errno)));
  if (static_cast<std::size_t>(st.st_size) > kMaxFileBytes) return fail("file is larger than 16 MiB (16777216 bytes)");
  std::ostringstream text;
  text << in.rdbuf();
  return add(path, text.str());
}

std::string FileSet::where(Position p) const {
  if (p.file < 0 || p.file >= size()) return "<predefined>";
  if (p.line <= 0) return file(p.file).path;
  return fmt::format("{}:{}:{}", file(p.file).path, p.line, p.column);
}

}  // namespace t800emu::occam2
