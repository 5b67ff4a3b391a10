#pragma once
// The INMOS occam maths library functions the kernels use (snglmath.lib SIN/COS, dblmath.lib
// DSIN/DCOS; KRoC modules/inmoslibs/libsrc/maths, V1.1 27/03/90), transliterated line by line
// into costed arithmetic, so that their cycle cost is derived from the library's own
// algorithm (t800-timing.md §7) and their values are the library's values.
#include <type_traits>

#include "emulator/t800/costed.hpp"

namespace t800emu::kernels {

using t800::Fp;
using t800::Real32;
using t800::Real64;
using t800::Workspace;

// REAL32 FUNCTION SIN/COS (VAL REAL32 X): the argument is passed by value in a word.
Fp<float> SIN(Workspace& caller, const Real32& x);
Fp<float> COS(Workspace& caller, const Real32& x);
// An expression argument is first stored to a temporary of the caller.
Fp<float> SIN(Workspace& caller, Fp<float> x);
Fp<float> COS(Workspace& caller, Fp<float> x);

// REAL64 FUNCTION DSIN/DCOS (VAL REAL64 X): passed by reference.
Fp<double> DSIN(Workspace& caller, const Real64& x);
Fp<double> DCOS(Workspace& caller, const Real64& x);
Fp<double> DSIN(Workspace& caller, Fp<double> x);
Fp<double> DCOS(Workspace& caller, Fp<double> x);

// The routines once their argument is passed (`ldl x` or a temporary for REAL32, its address
// for REAL64): what the occam interpreter calls after passing the argument its own way.
Fp<float> SIN_body(Workspace& caller, float x);
Fp<float> COS_body(Workspace& caller, float x);
Fp<double> DSIN_body(Workspace& caller, double x);
Fp<double> DCOS_body(Workspace& caller, double x);

// The other REAL32 routines of snglmath.lib, called the same way (VAL REAL32 X in a word):
// inmos_maths_atan.cpp (atanfl.occ), inmos_maths_asin_acos.cpp (asinfl.occ, acosfl.occ),
// inmos_maths_exp_log.cpp (expfl.occ, alogfl.occ), inmos_maths_hyperbolic.cpp (hyperfl.occ).
Fp<float> ATAN_body(Workspace& caller, float x);
Fp<float> ASIN_body(Workspace& caller, float x);
Fp<float> ACOS_body(Workspace& caller, float x);
Fp<float> EXP_body(Workspace& caller, float x);
Fp<float> ALOG_body(Workspace& caller, float x);
Fp<float> ALOG10_body(Workspace& caller, float x);
Fp<float> SINH_body(Workspace& caller, float x);
Fp<float> COSH_body(Workspace& caller, float x);
Fp<float> TANH_body(Workspace& caller, float x);
// TAN (tanfl.occ, inmos_maths_tan.cpp), ATAN2 (atanfl.occ, beside ATAN) and POWER (powfl.occ,
// inmos_maths_power.cpp), which divide or pass NaNs on with REAL32OP (ieee32_op.cpp). A
// two-argument routine takes its first argument in A, its second in B: the caller has loaded
// them (ldl second; ldl first).
Fp<float> TAN_body(Workspace& caller, float x);
Fp<float> ATAN2_body(Workspace& caller, float u, float v);
Fp<float> POWER_body(Workspace& caller, float base, float expn);
// REAL64 routines of dblmath.lib (VAL REAL64 X by reference): inmos_maths_dasin_dacos.cpp
// (dasinfl.occ, dacosfl.occ).
Fp<double> DASIN_body(Workspace& caller, double x);
Fp<double> DACOS_body(Workspace& caller, double x);
// inmos_maths_dexp_dlog.cpp (dexpfl.occ, dalogfl.occ) and inmos_maths_dhyperbolic.cpp
// (dhyperfl.occ): the REAL64 routines that call DSCALEB, DFLOATING.UNPACK and DIEEECOMPARE
// (inmos_real64_support.hpp).
Fp<double> DEXP_body(Workspace& caller, double x);
Fp<double> DALOG_body(Workspace& caller, double x);
Fp<double> DALOG10_body(Workspace& caller, double x);
Fp<double> DSINH_body(Workspace& caller, double x);
Fp<double> DCOSH_body(Workspace& caller, double x);
Fp<double> DTANH_body(Workspace& caller, double x);
// REAL64 routines whose division is REAL64OP (real64_op.hpp, the compiler library's integer
// arithmetic on a T800): inmos_maths_dtan.cpp (dtanfl.occ), inmos_maths_datan.cpp (datanfl.occ:
// DATAN's own divisions are fpdivdb; DATAN2 (U, V), whose V / U is REAL64OP, passed `ldlp V; ldlp U`).
Fp<double> DTAN_body(Workspace& caller, double x);
Fp<double> DATAN_body(Workspace& caller, double x);
Fp<double> DATAN2_body(Workspace& caller, double u, double v);

// COS and SIN in a kernel's own precision: the REAL32 library's, or DCOS and DSIN for REAL64.
template <class F, class X>
Fp<F> cos_of(Workspace& caller, const X& x) {
  if constexpr (std::is_same_v<F, float>) return COS(caller, x);
  else return DCOS(caller, x);
}
template <class F, class X>
Fp<F> sin_of(Workspace& caller, const X& x) {
  if constexpr (std::is_same_v<F, float>) return SIN(caller, x);
  else return DSIN(caller, x);
}

}  // namespace t800emu::kernels
