#include "emulator/session/registry.hpp"

#include <stdexcept>

namespace t800emu::session {

void Registry::add(ProgramSpec p) {
  if (program(p.name) != nullptr) throw std::invalid_argument("a program named " + p.name + " is registered already");
  programs_.push_back(std::move(p));
}

void Registry::add(std::shared_ptr<const program::Controller> c) {
  if (controller(c->name()) != nullptr) throw std::invalid_argument("a controller named " + c->name() + " is registered already");
  controllers_.push_back(std::move(c));
}

const ProgramSpec* Registry::program(std::string_view name) const {
  for (const auto& p : programs_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const program::Controller* Registry::controller(std::string_view name) const {
  for (const auto& c : controllers_) {
    if (c->name() == name) return c.get();
  }
  return nullptr;
}

}  // namespace t800emu::session
