#include "emulator/program/controller.hpp"

#include <algorithm>
#include <stdexcept>

namespace t800emu::program {

std::size_t ControllerShape::variable(std::string_view name) const {
  const auto it = std::find(variables.begin(), variables.end(), name);
  if (it == variables.end()) throw std::out_of_range("controller " + controller + " has no variable " + std::string(name));
  return static_cast<std::size_t>(it - variables.begin());
}

bool ControllerShape::is_input(std::size_t v) const {
  if (std::find(sample.begin(), sample.end(), v) != sample.end()) return true;
  return std::any_of(history.begin(), history.end(), [v](const auto& h) { return h.second == v; });
}

}  // namespace t800emu::program
