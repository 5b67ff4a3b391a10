#pragma once
// Processes of a running occam program: each construct runs and charges the code the INMOS
// compiler emits for it (docs/cost-model.md, "occam 2 programs").
#include "emulator/occam2run/expression.hpp"
#include "emulator/sim/task.hpp"

namespace t800emu::occam2run {

// Runs p, which may wait (Process::waits).
sim::Task execute(Ctx& cx, Activation& a, const occam2::Process& p);
// Runs p, which does not wait, without a coroutine.
void run(Ctx& cx, Activation& a, const occam2::Process& p);

// The specifications of a scope, made in `a` (variables, channels, abbreviations), charged.
void declare_specs(Ctx& cx, Activation& a, const std::vector<occam2::SpecPtr>& specs);

// A PROC's call: binds the arguments in a new activation and frame, and runs the body.
sim::Task call_proc(Ctx& cx, Activation& a, const occam2::Process& call);
void call_proc_now(Ctx& cx, Activation& a, const occam2::Process& call);

}  // namespace t800emu::occam2run
