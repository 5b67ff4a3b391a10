#include "tools/app/call_command.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "occam_kernels/maths/call_cost.hpp"
#include "tools/app/number_text.hpp"

namespace t800emu::app {
namespace {

std::string routine_names() {
  std::string out;
  const auto routines = kernels::maths_routines();
  for (std::size_t i = 0; i < routines.size(); ++i) {
    out += i == 0 ? "" : i + 1 == routines.size() ? " or " : ", ";
    out += routines[i].name;
  }
  return out;
}

}  // namespace

bool call_cost_text(const CallRequest& request, bool json, std::string& text, std::string& error) {
  if (!request.call) {
    error = "--arg needs --call (costs --call NAME --arg X)";
    return false;
  }
  if (!request.arg) {
    error = "--call needs --arg (costs --call NAME --arg X)";
    return false;
  }
  const kernels::MathsRoutine* routine = kernels::find_maths_routine(*request.call);
  if (routine == nullptr) {
    error = fmt::format("--call '{}' is not a costed library routine (expected {})", *request.call, routine_names());
    return false;
  }
  // --arg as the user wrote it: X, or X,Y for a routine of two (ATAN2 (X, Y), SCALEB (X, n));
  // each a decimal number (a leading + allowed), finite; n an integer.
  std::vector<std::string_view> texts;
  for (std::string_view rest = *request.arg;;) {
    const auto comma = rest.find(',');
    texts.push_back(rest.substr(0, comma));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (texts.size() != static_cast<std::size_t>(routine->arity())) {
    error = routine->arity() == 1 ? fmt::format("--arg '{}' is not a number", *request.arg)
                                  : fmt::format("--call {} takes two arguments: --arg X,{}", routine->name, routine->integer_second() ? "N" : "Y");
    return false;
  }
  double args[2] = {0, 0};
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const NumberText read = parse_real(texts[i], args[i]);
    if (read != NumberText::ok) {
      error = fmt::format("--arg '{}' is not a {}number", texts[i], read == NumberText::not_finite ? "finite " : "");
      return false;
    }
  }
  if (routine->integer_second() && (args[1] != static_cast<double>(static_cast<std::int32_t>(args[1])) || args[1] < -2147483648.0 || args[1] > 2147483647.0)) {
    error = fmt::format("--arg '{}': {}'s second argument is an INT", texts[1], routine->name);
    return false;
  }
  const auto c = kernels::call_cost(*request.call, args[0], args[1]);
  if (!c) throw std::logic_error("call_cost refused a listed routine");
  const std::string shown = texts.size() == 1 ? fmt::format("{}", args[0]) : fmt::format("{}, {}", args[0], args[1]);
  // One call's cycles: `DSIN (0.85) REAL64: 1234 cycles = 61.700 us at 20 MHz, result 0.75128...`.
  if (json) {
    nlohmann::ordered_json j;
    j["call"] = c->routine->name;
    if (texts.size() == 1) j["arg"] = args[0];
    else j["arg"] = {args[0], args[1]};
    j["cycles"] = c->cycles;
    j["precision"] = c->routine->precision();
    text = j.dump() + "\n";
  } else {
    text = fmt::format("{} ({}) {}: {} cycles = {:.3f} us at 20 MHz, result {}\n", c->routine->name, shown, c->routine->precision(), c->cycles,
                       static_cast<double>(c->cycles) * 0.05, c->value);
  }
  return true;
}

}  // namespace t800emu::app
