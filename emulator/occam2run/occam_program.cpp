#include "emulator/occam2run/occam_program.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "emulator/occam2/front_end.hpp"
#include "emulator/occam2run/console.hpp"
#include "emulator/occam2run/interpreter.hpp"

namespace t800emu::occam2run {

namespace {

// What the run keeps: the program, its interpreter and its console, whose output goes into the
// run's record (the report shows it).
struct OccamInstance final : session::ProgramInstance {
  explicit OccamInstance(program::ProgramRecord& r) : console("", r.console_screen, r.console_error) {}
  std::optional<occam2::Compilation> compilation;
  std::optional<Interpreter> interpreter;
  Console console;
};

net::SourceLocation where_set(const session::ProgramContext& ctx, std::string_view name) {
  const net::SourceLocation* at = ctx.parameters.set_at(name);
  return at != nullptr ? *at : ctx.topology.program_where;
}

std::unique_ptr<session::ProgramInstance> build(const session::ProgramContext& ctx) {
  const std::string& file = ctx.parameters.text("file");
  const net::SourceLocation at = where_set(ctx, "file");
  if (file.empty()) throw net::TopologyError(ctx.topology.program_where, "PROGRAM occam needs PARAM file = NAME.occ (the occam 2 source)");
  std::filesystem::path path(file);
  if (path.is_relative() && at.file != "command line" && at.file != "default" && !at.file.empty()) {
    path = std::filesystem::path(at.file).parent_path() / path;
  }
  auto instance = std::make_unique<OccamInstance>(ctx.record);
  try {
    instance->compilation.emplace(occam2::compile_file(path.string()));
    instance->interpreter.emplace(*instance->compilation);
  } catch (const occam2::CompileError& e) {
    throw net::TopologyError(at, e.what());
  }
  Interpreter& program = *instance->interpreter;
  std::vector<Interpreter::Component> parts;
  try {
    parts = program.components();
  } catch (const occam2::CompileError& e) {
    throw net::TopologyError(ctx.topology.program_where, e.what());
  }
  // each component on the node its PLACE names; every component placed, every PLACE a component
  std::map<std::string, const net::PlaceSpec*, std::less<>> placed;
  for (const auto& p : ctx.topology.places) placed[p.process] = &p;
  std::vector<Interpreter::Placement> placements;
  std::vector<const net::PlaceSpec*> place_of;
  for (const auto& c : parts) {
    const auto it = placed.find(c.name);
    if (it == placed.end()) {
      throw net::TopologyError(ctx.topology.program_where,
                               fmt::format("{} (the PAR's component at {}) is not PLACEd: PLACE {} ON <node>", c.name,
                                           instance->compilation->files.where(c.pos), c.name));
    }
    t800::Processor* cpu = ctx.network.processor(it->second->node);
    placements.push_back({cpu, it->second->priority == net::Priority::high ? occam::Priority::high : occam::Priority::low});
    place_of.push_back(it->second);
    placed.erase(it);
  }
  if (!placed.empty()) {
    const net::PlaceSpec& p = *placed.begin()->second;
    std::string names;
    for (const auto& c : parts) names += (names.empty() ? "" : ", ") + c.name;
    throw net::TopologyError(p.where, fmt::format("the occam program has no component {}, expected one of {}", p.process, names));
  }
  const auto join = [&](occam::ChannelBase& c, std::size_t writer, std::size_t reader) {
    return ctx.network.join(c, place_of[writer]->node, place_of[reader]->node);
  };
  try {
    program.start_placed(placements, ctx.network.environment(), t800::CompileOptions{},
                         {&instance->console.keyboard(), &instance->console.screen(), &instance->console.error()}, join);
  } catch (const PlacementError& e) {
    throw net::TopologyError(place_of[e.component()]->where, e.what());
  }
  // the instance outlives the network (session.cpp, State)
  ctx.network.describe_source_places_with([&program](const occam::Process& p) { return program.whereabouts(p); });
  return instance;
}

}  // namespace

void register_occam_program(session::Registry& registry) {
  registry.add(session::ProgramSpec{
      "occam",
      "an occam 2 program (PARAM file): its entry PROC's PAR of PROC calls, each PLACEd on a node, channels between nodes on links",
      false, false, {program::ParameterSpec::text("file", "", "the occam 2 source, from the topology file's folder")}, build});
}

}  // namespace t800emu::occam2run
