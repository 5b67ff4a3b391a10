#include "occam_kernels/controllers/controller_2dof.hpp"

namespace t800emu::kernels {

const char* to_string(Precision p) { return p == Precision::real32 ? "REAL32" : "REAL64"; }
const char* to_string(TrigPlacement t) { return t == TrigPlacement::once ? "once" : "where-written"; }

template <class F>
typename Controller2Dof<F>::R Controller2Dof<F>::parameter(double v) {
  const F value = static_cast<F>(v);
  return options.parameters_as_variables ? R(ws, value) : R::val(ws, value);
}

template <class F>
Controller2Dof<F>::Controller2Dof(occam::Process& p, t800::MemoryConfig memory,
                                  const RobotParameters& r, const ControllerOptions& o)
    : options(o),
      ws(p, memory, o.compile),
      q1(ws), q2(ws), q1d(ws), q2d(ws), dq1d(ws), dq2d(ws), ddq1d(ws), ddq2d(ws),
      q1_old(ws), q2_old(ws),
      dq1(ws), dq2(ws), c1(ws), c2(ws), s2(ws), c12(ws), h11(ws), h12(ws), h21(ws), g2(ws),
      a1(ws), a2(ws), c11(ws), c12v(ws), c21(ws), g1(ws),
      A1(ws), A2(ws), B1(ws), B2(ws),
      tau1(ws), tau2(ws),
      DT(parameter(o.period_s)), m1(parameter(r.m1)), l1(parameter(r.l1)), d1(parameter(r.d1)),
      j1(parameter(r.j1)), m2(parameter(r.m2())), d2(parameter(r.d2())), j2(parameter(r.j2())),
      g(parameter(r.g)), kp1(parameter(r.kp1)), kp2(parameter(r.kp2)), kv1(parameter(r.kv1)),
      kv2(parameter(r.kv2)),
      // (e7) h22 = m2 d2^2 + j2, off-line.
      h22(parameter(r.m2() * r.d2() * r.d2() + r.j2())),
      two(R::val(ws, F{2})) {}

template <class F>
void Controller2Dof<F>::take_sample(const Sample<F>& s) {
  q1.preset(s.q1); q2.preset(s.q2);
  q1d.preset(s.q1d); q2d.preset(s.q2d);
  dq1d.preset(s.dq1d); dq2d.preset(s.dq2d);
  ddq1d.preset(s.ddq1d); ddq2d.preset(s.ddq2d);
}

template <class F>
Fp<F> Controller2Dof<F>::cos_of(const R& x) {
  if constexpr (std::is_same_v<F, float>) return COS(ws, x);
  else return DCOS(ws, x);
}
template <class F>
Fp<F> Controller2Dof<F>::cos_of(Fp<F> x) {
  if constexpr (std::is_same_v<F, float>) return COS(ws, x);
  else return DCOS(ws, x);
}
template <class F>
Fp<F> Controller2Dof<F>::sin_of(const R& x) {
  if constexpr (std::is_same_v<F, float>) return SIN(ws, x);
  else return DSIN(ws, x);
}

// One unit of work (operations.hpp): the expression as the paper writes it. With the
// trigonometric values where written, the library is called inside the expression.
template <class F>
void Controller2Dof<F>::evaluate(Operation op) {
  const bool once = options.trig == TrigPlacement::once;
  switch (op) {
    // Level 1: (e1), (e2), (e5), (e6), (e12); with trigonometric values computed once, also
    // COS q2, SIN q2, COS q1 and COS (q1 + q2) for the levels after.
    case Operation::e1: dq1 = (q1 - q1_old) / DT; break;
    case Operation::e2: dq2 = (q2 - q2_old) / DT; break;
    case Operation::cos_q2: c2 = cos_of(q2); break;
    case Operation::sin_q2: s2 = sin_of(q2); break;
    case Operation::cos_q1: c1 = cos_of(q1); break;
    case Operation::cos_q12: c12 = cos_of(q1 + q2); break;
    case Operation::e5:
      if (once) h11 = (((m1 * (d1 * d1)) + (m2 * (((l1 * l1) + (d2 * d2)) + (((two * l1) * d2) * c2)))) + j1) + j2;
      else h11 = (((m1 * (d1 * d1)) + (m2 * (((l1 * l1) + (d2 * d2)) + (((two * l1) * d2) * cos_of(q2))))) + j1) + j2;
      break;
    case Operation::e6:
      if (once) h12 = (m2 * ((d2 * d2) + ((l1 * d2) * c2))) + j2;
      else h12 = (m2 * ((d2 * d2) + ((l1 * d2) * cos_of(q2)))) + j2;
      h21 = h12;
      break;
    case Operation::e12:
      if (once) g2 = ((g * m2) * d2) * c12;
      else g2 = ((g * m2) * d2) * cos_of(q1 + q2);
      break;
    // Level 2: (e3), (e4), (e8), (e9), (e10), (e11); c22 = 0.
    case Operation::e3: a1 = (ddq1d - (kv1 * (dq1 - dq1d))) - (kp1 * (q1 - q1d)); break;
    case Operation::e4: a2 = (ddq2d - (kv2 * (dq2 - dq2d))) - (kp2 * (q2 - q2d)); break;
    case Operation::e8:
      if (once) c11 = (((-m2 * l1) * d2) * dq2) * s2;
      else c11 = (((-m2 * l1) * d2) * dq2) * sin_of(q2);
      break;
    case Operation::e9:
      if (once) c12v = (((-m2 * l1) * d2) * s2) * (dq1 + dq2);
      else c12v = (((-m2 * l1) * d2) * sin_of(q2)) * (dq1 + dq2);
      break;
    case Operation::e10:
      if (once) c21 = (((m2 * l1) * d2) * dq1) * s2;
      else c21 = (((m2 * l1) * d2) * dq1) * sin_of(q2);
      break;
    case Operation::e11:
      if (once) g1 = g2 + ((((m1 * d1) + (m2 * l1)) * g) * c1);
      else g1 = g2 + ((((m1 * d1) + (m2 * l1)) * g) * cos_of(q1));
      break;
    // Level 3: (e16)-(e19).
    case Operation::e16: A1 = (h11 * a1) + (h12 * a2); break;
    case Operation::e17: A2 = (h21 * a1) + (h22 * a2); break;
    case Operation::e18: B1 = (c11 * dq1) + (c12v * dq2); break;
    case Operation::e19: B2 = c21 * dq1; break;
    // Level 4: (e20), (e21).
    case Operation::e20: tau1 = (A1 + B1) + g1; break;
    case Operation::e21: tau2 = (A2 + B2) + g2; break;
  }
}

template <class F>
void Controller2Dof<F>::level(int n) {
  for (const OperationSpec& s : level_operations(n, options.trig)) evaluate(s.op);
}

template <class F>
typename Controller2Dof<F>::R& Controller2Dof<F>::variable(Variable v) {
  switch (v) {
    case Variable::q1: return q1;
    case Variable::q2: return q2;
    case Variable::q1d: return q1d;
    case Variable::q2d: return q2d;
    case Variable::dq1d: return dq1d;
    case Variable::dq2d: return dq2d;
    case Variable::ddq1d: return ddq1d;
    case Variable::ddq2d: return ddq2d;
    case Variable::q1_old: return q1_old;
    case Variable::q2_old: return q2_old;
    case Variable::dq1: return dq1;
    case Variable::dq2: return dq2;
    case Variable::c1: return c1;
    case Variable::c2: return c2;
    case Variable::s2: return s2;
    case Variable::c12: return c12;
    case Variable::h11: return h11;
    case Variable::h12: return h12;
    case Variable::h21: return h21;
    case Variable::g2: return g2;
    case Variable::a1: return a1;
    case Variable::a2: return a2;
    case Variable::c11: return c11;
    case Variable::c12v: return c12v;
    case Variable::c21: return c21;
    case Variable::g1: return g1;
    case Variable::A1: return A1;
    case Variable::A2: return A2;
    case Variable::B1: return B1;
    case Variable::B2: return B2;
    case Variable::tau1: return tau1;
    case Variable::tau2: return tau2;
  }
  return q1;
}

template <class F>
void Controller2Dof<F>::shift_history() {
  q1_old = q1;
  q2_old = q2;
}

template class Controller2Dof<float>;
template class Controller2Dof<double>;

}  // namespace t800emu::kernels
