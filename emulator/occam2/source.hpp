// Source positions and the set of files a program is read from (the root file and every
// #INCLUDE). Every AST node keeps a Position so later passes (costing, running) can report
// file:line as the front end does.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace t800emu::occam2 {

// 1-based line and column (columns count bytes; occam source is ASCII outside comments).
struct Position {
  int file = -1;  // index into the FileSet; -1: predefined (no file)
  int line = 0;
  int column = 0;
};

struct SourceFile {
  std::string path;  // as given (the root) or resolved against the including file's folder
  std::string text;
};

// Owns the text of every file read; positions refer to files by index.
class FileSet {
 public:
  // Reads `path`; an unreadable file is a CompileError at `from` (the #INCLUDE), or with no
  // position for the root file. Returns the file's index.
  int load(const std::string& path, Position from);
  // For tests and the fuzzer: a file whose text is given.
  int add(std::string path, std::string text);

  const SourceFile& file(int index) const { return *files_.at(static_cast<std::size_t>(index)); }
  int size() const { return static_cast<int>(files_.size()); }
  // "path:line:column", or "path" when the position has no line.
  std::string where(Position p) const;

 private:
  std::vector<std::unique_ptr<SourceFile>> files_;
};

}  // namespace t800emu::occam2
