#include "emulator/trace/trace_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

namespace t800emu::trace {

std::string folder_problem(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) return {};
  std::error_code ec;
  const auto status = fs::status(folder, ec);
  if (!fs::exists(status)) return fmt::format("cannot write {}: folder {} does not exist", path, folder.string());
  if (!fs::is_directory(status)) return fmt::format("cannot write {}: {} is not a folder", path, folder.string());
  return {};
}

bool write_file(const std::string& path, const std::string& text, std::string& error) {
  namespace fs = std::filesystem;
  if (error = folder_problem(path); !error.empty()) return false;
  const fs::path target(path);
  fs::path tmp = target;
  tmp += ".t800emu-tmp";
  std::error_code ec;
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      const int why = errno;
      error = fmt::format("cannot write {}: cannot create {}: {}", path, tmp.string(),
                          why != 0 ? std::strerror(why) : "unknown reason");
      return false;
    }
    out << text;
    out.flush();
    if (!out) {
      error = fmt::format("cannot write {}: writing {} failed", path, tmp.string());
      out.close();
      fs::remove(tmp, ec);
      return false;
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    error = fmt::format("cannot write {}: {}", path, ec.message());
    fs::remove(tmp, ec);
    return false;
  }
  return true;
}

}  // namespace t800emu::trace
