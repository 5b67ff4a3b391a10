#include "tools/app/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

namespace t800emu::app {

std::string cannot_create_reason(const std::string& path, int errno_value) {
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!folder.empty() && !std::filesystem::exists(folder, ec)) return fmt::format("no folder {}", folder.string());
  if (!folder.empty() && !std::filesystem::is_directory(folder, ec)) return fmt::format("{} is not a folder", folder.string());
  return std::strerror(errno_value);
}

AtomicFile::~AtomicFile() { discard(); }

bool AtomicFile::open(const std::string& path, std::string& error) {
  discard();
  if (path.empty()) {
    error = "cannot write a file with an empty name";
    return false;
  }
  // A folder is refused here, before any work: the temporary file would be created beside or
  // inside it and only the rename would fail ("dir/" gave "Not a directory").
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    error = fmt::format("cannot write {}: {}", path, std::strerror(EISDIR));
    return false;
  }
  path_ = path;
  tmp_ = path + ".t800emu-tmp";
  errno = 0;
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (file_ == nullptr) {
    error = fmt::format("cannot write {}: {}", path, cannot_create_reason(tmp_, errno));
    return false;
  }
  failed_ = false;
  return true;
}

void AtomicFile::write(std::string_view text) {
  if (file_ != nullptr && !failed_ && std::fwrite(text.data(), 1, text.size(), file_) != text.size()) failed_ = true;
}

bool AtomicFile::commit(std::string& error) {
  if (file_ == nullptr) {
    error = fmt::format("cannot write {}: not open", path_);
    return false;
  }
  const bool written = !failed_ && std::fflush(file_) == 0;
  const int why = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!written || !closed) {
    error = fmt::format("cannot write {}: {}", path_, std::strerror(why != 0 ? why : EIO));
    discard();
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    error = fmt::format("cannot write {}: {}", path_, ec.message());
    discard();
    return false;
  }
  tmp_.clear();
  return true;
}

void AtomicFile::discard() {
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (!tmp_.empty()) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
    tmp_.clear();
  }
}

}  // namespace t800emu::app
