#pragma once
// A Timeline as a Value Change Dump (IEEE 1364 §18) for GTKWave: docs/traces.md. Each link
// wire is a 1-bit signal at bit level (a data packet: 1 1 d0..d7 0, least significant bit
// first; an ack: 1 0; low when idle), each processor an integer signal: the id of the process
// that has its CPU (0: none, idle), the ids listed in the header's $comment. Timescale 1 ps,
// so every edge is exact. Deterministic.
#include <string>

#include "emulator/trace/recorder.hpp"

namespace t800emu::trace {

std::string vcd(const Timeline& timeline);

}  // namespace t800emu::trace
