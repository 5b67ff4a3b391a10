#pragma once
// The controller's work as units: one expression of §4.1 each ((e1)..(e21) on-line), plus, when
// the trigonometric values are computed once, the four library calls. The single CPU evaluates
// them in the order listed, level by level; the computer farm (§4.4, Figure 4) sends each to a
// worker with its operands and gets the results back. Message layouts: docs/kernels.md.
#include <array>
#include <cstdint>
#include <span>

namespace t800emu::kernels {

enum class TrigPlacement;

// The per-period variables a unit reads or writes (parameters and off-line values, being in
// every worker's copy of the program, never travel).
enum class Variable : std::uint8_t {
  q1, q2, q1d, q2d, dq1d, dq2d, ddq1d, ddq2d, q1_old, q2_old,
  dq1, dq2, c1, c2, s2, c12, h11, h12, h21, g2,
  a1, a2, c11, c12v, c21, g1,
  A1, A2, B1, B2,
  tau1, tau2,
};
inline constexpr std::size_t kVariables = static_cast<std::size_t>(Variable::tau2) + 1;
const char* to_string(Variable v);
// A unique name (to_string's c12 is both COS (q1+q2) and the Coriolis term; this calls the
// latter c12v).
const char* variable_name(Variable v);

enum class Operation : std::uint8_t {
  e1, e2, cos_q2, sin_q2, cos_q1, cos_q12, e5, e6, e12,  // level 1
  e3, e4, e8, e9, e10, e11,                               // level 2
  e16, e17, e18, e19,                                     // level 3
  e20, e21,                                               // level 4
};
inline constexpr std::size_t kOperations = static_cast<std::size_t>(Operation::e21) + 1;
const char* to_string(Operation op);
// COS q2, SIN q2, COS q1, COS (q1+q2): library calls computed once, not expressions of §4.1.
bool is_library_call(Operation op);

inline constexpr std::size_t kMaxOperands = 5;  // (e3), (e4)
inline constexpr std::size_t kMaxResults = 2;   // (e6) gives h12 and h21

struct OperationSpec {
  Operation op;
  int level;
  std::array<Variable, kMaxOperands> operands;
  std::uint8_t operand_count;
  std::array<Variable, kMaxResults> results;
  std::uint8_t result_count;
  std::span<const Variable> inputs() const { return {operands.data(), operand_count}; }
  std::span<const Variable> outputs() const { return {results.data(), result_count}; }
};

// The units of one level (1..4) in the order the single-CPU program writes them. With the
// trigonometric values where written, the library calls are inside (e5), (e6), (e12), (e8)-(e11)
// and their operands are q1, q2 instead of the cosines and sines.
std::span<const OperationSpec> level_operations(int level, TrigPlacement trig);
// The spec of one unit under a trig placement (the library-call units exist only with `once`).
const OperationSpec& operation_spec(Operation op, TrigPlacement trig);

}  // namespace t800emu::kernels
