#pragma once
// One registry of programs and controllers, filled by the shipped kernels
// (kernels::register_shipped) and by users alike; a topology names what it runs from it.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "emulator/program/controller.hpp"
#include "emulator/session/program.hpp"

namespace t800emu::session {

class Registry {
 public:
  // Throws std::invalid_argument if the name is taken.
  void add(ProgramSpec program);
  void add(std::shared_ptr<const program::Controller> controller);

  const ProgramSpec* program(std::string_view name) const;
  const program::Controller* controller(std::string_view name) const;
  const std::vector<ProgramSpec>& programs() const { return programs_; }
  const std::vector<std::shared_ptr<const program::Controller>>& controllers() const { return controllers_; }
  // The controller a program runs when no PARAM controller says (the first registered).
  const program::Controller* default_controller() const { return controllers_.empty() ? nullptr : controllers_.front().get(); }

 private:
  std::vector<ProgramSpec> programs_;
  std::vector<std::shared_ptr<const program::Controller>> controllers_;
};

}  // namespace t800emu::session
