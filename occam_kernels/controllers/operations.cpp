#include "occam_kernels/controllers/operations.hpp"

#include <stdexcept>

#include "occam_kernels/controllers/controller_2dof.hpp"

namespace t800emu::kernels {

namespace {

using V = Variable;
using O = Operation;

constexpr OperationSpec unit(O op, int level, std::initializer_list<V> in, std::initializer_list<V> out) {
  OperationSpec s{op, level, {}, 0, {}, 0};
  for (V v : in) s.operands[s.operand_count++] = v;
  for (V v : out) s.results[s.result_count++] = v;
  return s;
}

// Operands as the expressions in controller_2dof.cpp read them.
const OperationSpec kLevel1Once[] = {
    unit(O::e1, 1, {V::q1, V::q1_old}, {V::dq1}),
    unit(O::e2, 1, {V::q2, V::q2_old}, {V::dq2}),
    unit(O::cos_q2, 1, {V::q2}, {V::c2}),
    unit(O::sin_q2, 1, {V::q2}, {V::s2}),
    unit(O::cos_q1, 1, {V::q1}, {V::c1}),
    unit(O::cos_q12, 1, {V::q1, V::q2}, {V::c12}),
    unit(O::e5, 1, {V::c2}, {V::h11}),
    unit(O::e6, 1, {V::c2}, {V::h12, V::h21}),
    unit(O::e12, 1, {V::c12}, {V::g2}),
};
const OperationSpec kLevel1WhereWritten[] = {
    unit(O::e1, 1, {V::q1, V::q1_old}, {V::dq1}),
    unit(O::e2, 1, {V::q2, V::q2_old}, {V::dq2}),
    unit(O::e5, 1, {V::q2}, {V::h11}),
    unit(O::e6, 1, {V::q2}, {V::h12, V::h21}),
    unit(O::e12, 1, {V::q1, V::q2}, {V::g2}),
};
const OperationSpec kLevel2Once[] = {
    unit(O::e3, 2, {V::ddq1d, V::dq1, V::dq1d, V::q1, V::q1d}, {V::a1}),
    unit(O::e4, 2, {V::ddq2d, V::dq2, V::dq2d, V::q2, V::q2d}, {V::a2}),
    unit(O::e8, 2, {V::dq2, V::s2}, {V::c11}),
    unit(O::e9, 2, {V::s2, V::dq1, V::dq2}, {V::c12v}),
    unit(O::e10, 2, {V::dq1, V::s2}, {V::c21}),
    unit(O::e11, 2, {V::g2, V::c1}, {V::g1}),
};
const OperationSpec kLevel2WhereWritten[] = {
    unit(O::e3, 2, {V::ddq1d, V::dq1, V::dq1d, V::q1, V::q1d}, {V::a1}),
    unit(O::e4, 2, {V::ddq2d, V::dq2, V::dq2d, V::q2, V::q2d}, {V::a2}),
    unit(O::e8, 2, {V::dq2, V::q2}, {V::c11}),
    unit(O::e9, 2, {V::q2, V::dq1, V::dq2}, {V::c12v}),
    unit(O::e10, 2, {V::dq1, V::q2}, {V::c21}),
    unit(O::e11, 2, {V::g2, V::q1}, {V::g1}),
};
const OperationSpec kLevel3[] = {
    unit(O::e16, 3, {V::h11, V::a1, V::h12, V::a2}, {V::A1}),
    unit(O::e17, 3, {V::h21, V::a1, V::a2}, {V::A2}),
    unit(O::e18, 3, {V::c11, V::dq1, V::c12v, V::dq2}, {V::B1}),
    unit(O::e19, 3, {V::c21, V::dq1}, {V::B2}),
};
const OperationSpec kLevel4[] = {
    unit(O::e20, 4, {V::A1, V::B1, V::g1}, {V::tau1}),
    unit(O::e21, 4, {V::A2, V::B2, V::g2}, {V::tau2}),
};

}  // namespace

std::span<const OperationSpec> level_operations(int level, TrigPlacement trig) {
  const bool once = trig == TrigPlacement::once;
  switch (level) {
    case 1: return once ? std::span<const OperationSpec>(kLevel1Once) : std::span<const OperationSpec>(kLevel1WhereWritten);
    case 2: return once ? std::span<const OperationSpec>(kLevel2Once) : std::span<const OperationSpec>(kLevel2WhereWritten);
    case 3: return kLevel3;
    case 4: return kLevel4;
    default: return {};
  }
}

const OperationSpec& operation_spec(Operation op, TrigPlacement trig) {
  // Indexed once from the level tables, so a lookup per farm message is one array access.
  struct Index {
    std::array<const OperationSpec*, kOperations> once{}, where_written{};
    Index() {
      for (int level = 1; level <= 4; ++level) {
        for (const auto& s : level_operations(level, TrigPlacement::once)) once[static_cast<std::size_t>(s.op)] = &s;
        for (const auto& s : level_operations(level, TrigPlacement::where_written)) where_written[static_cast<std::size_t>(s.op)] = &s;
      }
    }
  };
  static const Index index;
  const auto& table = trig == TrigPlacement::once ? index.once : index.where_written;
  const OperationSpec* s = static_cast<std::size_t>(op) < kOperations ? table[static_cast<std::size_t>(op)] : nullptr;
  if (s == nullptr) throw std::logic_error("an operation code no level has under this trig placement");
  return *s;
}

const char* to_string(Variable v) {
  static constexpr const char* kNames[kVariables] = {
      "q1", "q2", "q1d", "q2d", "dq1d", "dq2d", "ddq1d", "ddq2d", "q1.old", "q2.old",
      "dq1", "dq2", "c1", "c2", "s2", "c12", "h11", "h12", "h21", "g2",
      "a1", "a2", "c11", "c12", "c21", "g1", "A1", "A2", "B1", "B2", "tau1", "tau2"};
  return kNames[static_cast<std::size_t>(v)];
}

const char* variable_name(Variable v) { return v == Variable::c12v ? "c12v" : to_string(v); }

bool is_library_call(Operation op) {
  return op == Operation::cos_q2 || op == Operation::sin_q2 || op == Operation::cos_q1 || op == Operation::cos_q12;
}

const char* to_string(Operation op) {
  static constexpr const char* kNames[] = {"e1", "e2", "COS q2", "SIN q2", "COS q1", "COS (q1+q2)", "e5", "e6", "e12",
                                           "e3", "e4", "e8", "e9", "e10", "e11", "e16", "e17", "e18", "e19", "e20", "e21"};
  return kNames[static_cast<std::size_t>(op)];
}

}  // namespace t800emu::kernels
