#pragma once
// Writing a trace: whole or not at all (a temporary file in the same folder, then rename), and
// a message that says why not.
#include <string>

namespace t800emu::trace {

// Empty when `path` can be written as far as can be told before a run (its folder exists and is
// a folder), else why not: "cannot write P: folder F does not exist".
std::string folder_problem(const std::string& path);
// Writes text to path; false and a reason in `error` if it cannot.
bool write_file(const std::string& path, const std::string& text, std::string& error);

}  // namespace t800emu::trace
