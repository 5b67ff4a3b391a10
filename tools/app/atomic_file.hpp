#pragma once
// A file written whole or not at all: the text goes to a temporary file in the same folder,
// renamed over the target by commit(); dropped unless committed (a run that fails leaves
// nothing, nor a half-written file). `t800emu -o` and `--csv` write through it.
#include <cstdio>
#include <string>
#include <string_view>

namespace t800emu::app {

class AtomicFile {
 public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  // Creates the temporary file; false, with `error` naming the reason (no such folder, ...), if
  // it cannot.
  bool open(const std::string& path, std::string& error);
  void write(std::string_view text);
  // Flushes, closes and renames over the target; false, with the reason, if any step fails.
  bool commit(std::string& error);

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
  void discard();
};

// Why a file cannot be created at `path`, in words: "no folder out" when its folder is missing,
// else the system's reason.
std::string cannot_create_reason(const std::string& path, int errno_value);

}  // namespace t800emu::app
