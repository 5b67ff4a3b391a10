#include "occam_kernels/controller_2dof.hpp"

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

// Level 1: (e1), (e2), (e5), (e6), (e12); with trigonometric values computed once, also
// COS q2, SIN q2, COS q1 and COS (q1 + q2) for the levels after.
template <class F>
void Controller2Dof<F>::level1() {
  dq1 = (q1 - q1_old) / DT;  // (e1)
  dq2 = (q2 - q2_old) / DT;  // (e2)
  if (options.trig == TrigPlacement::once) {
    c2 = cos_of(q2);
    s2 = sin_of(q2);
    c1 = cos_of(q1);
    c12 = cos_of(q1 + q2);
    h11 = (((m1 * (d1 * d1)) + (m2 * (((l1 * l1) + (d2 * d2)) + (((two * l1) * d2) * c2)))) + j1) + j2;  // (e5)
    h12 = (m2 * ((d2 * d2) + ((l1 * d2) * c2))) + j2;  // (e6)
    h21 = h12;
    g2 = ((g * m2) * d2) * c12;  // (e12)
  } else {
    h11 = (((m1 * (d1 * d1)) + (m2 * (((l1 * l1) + (d2 * d2)) + (((two * l1) * d2) * cos_of(q2))))) + j1) + j2;
    h12 = (m2 * ((d2 * d2) + ((l1 * d2) * cos_of(q2)))) + j2;
    h21 = h12;
    g2 = ((g * m2) * d2) * cos_of(q1 + q2);
  }
}

// Level 2: (e3), (e4), (e8), (e9), (e10), (e11).
template <class F>
void Controller2Dof<F>::level2() {
  a1 = (ddq1d - (kv1 * (dq1 - dq1d))) - (kp1 * (q1 - q1d));  // (e3)
  a2 = (ddq2d - (kv2 * (dq2 - dq2d))) - (kp2 * (q2 - q2d));  // (e4)
  if (options.trig == TrigPlacement::once) {
    c11 = (((-m2 * l1) * d2) * dq2) * s2;          // (e8); c22 = 0
    c12v = (((-m2 * l1) * d2) * s2) * (dq1 + dq2);  // (e9)
    c21 = (((m2 * l1) * d2) * dq1) * s2;           // (e10)
    g1 = g2 + ((((m1 * d1) + (m2 * l1)) * g) * c1);  // (e11)
  } else {
    c11 = (((-m2 * l1) * d2) * dq2) * sin_of(q2);
    c12v = (((-m2 * l1) * d2) * sin_of(q2)) * (dq1 + dq2);
    c21 = (((m2 * l1) * d2) * dq1) * sin_of(q2);
    g1 = g2 + ((((m1 * d1) + (m2 * l1)) * g) * cos_of(q1));
  }
}

// Level 3: (e16)-(e19).
template <class F>
void Controller2Dof<F>::level3() {
  A1 = (h11 * a1) + (h12 * a2);   // (e16)
  A2 = (h21 * a1) + (h22 * a2);   // (e17)
  B1 = (c11 * dq1) + (c12v * dq2);  // (e18)
  B2 = c21 * dq1;                 // (e19)
}

// Level 4: (e20), (e21).
template <class F>
void Controller2Dof<F>::level4() {
  tau1 = (A1 + B1) + g1;  // (e20)
  tau2 = (A2 + B2) + g2;  // (e21)
}

template <class F>
void Controller2Dof<F>::level(int n) {
  switch (n) {
    case 1: level1(); break;
    case 2: level2(); break;
    case 3: level3(); break;
    case 4: level4(); break;
    default: break;
  }
}

template <class F>
void Controller2Dof<F>::shift_history() {
  q1_old = q1;
  q2_old = q2;
}

template class Controller2Dof<float>;
template class Controller2Dof<double>;

}  // namespace t800emu::kernels
