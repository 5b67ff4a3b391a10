#pragma once
// The shipped programs and controllers, registered as a user registers their own.
#include "emulator/session/registry.hpp"

namespace t800emu::kernels {

// Registers the controller paper-2dof and the programs single, pipeline and farm.
void register_shipped(session::Registry& registry);

// The mappings, for any registered controller (docs/kernels.md).
std::unique_ptr<session::ProgramInstance> build_single(const session::ProgramContext& ctx);
std::unique_ptr<session::ProgramInstance> build_pipeline(const session::ProgramContext& ctx);
std::unique_ptr<session::ProgramInstance> build_farm(const session::ProgramContext& ctx);

}  // namespace t800emu::kernels
