#pragma once
// What the REAL64 maths routines beyond DSIN/DCOS call (DEXP, DALOG, the hyperbolic functions,
// DATAN, DPOWER): the compiler-library routines of KRoC modules/inmoslibs/libsrc/forall that
// occ21 never inlines on a T800 (tools/occ21/be/gen2.c: DSCALEB, DFLOATING.UNPACK, DIEEECOMPARE
// are `falseval`), transliterated completely, in the instructions occ21-asm shows for each line
// (the library's own files compiled with `/work/shared/tools/occ21-asm`), and the inline FPU
// sequence of the predefined DMULBY2. The twins of inmos_real32_support.hpp.
//
// Where the model's rules differ from occ21's layout they are kept (docs/cost-model.md,
// "Workspace layout and constants"): slots in declaration order, a constant's address
// `ldc #40; ldpi` rather than occ21's constant pointer.
#include <cstdint>

#include "emulator/t800/costed.hpp"

namespace t800emu::kernels::inmos_library {

// DMULBY2 (x): fpumulby2. (DDIVBY2 is t800::divide_by_2.)
t800::Fp<double> multiply_by_2(t800::Fp<double> x);

// ---- DSCALEB (forall/dscaleb.occ, "T8 compiler library, V1.1 21/02/89") --------------------
// REAL64 FUNCTION DSCALEB (VAL REAL64 Y, VAL INT n): Y * 2^n, by multiplications by 2^1022 or
// 2^-1022 while n is out of the normal exponents' range, then one by 2^m built in the
// workspace (SHIFTRIGHT (m + Bias, 0, 12)). Every value of n and Y: a zero, an infinity or a
// NaN stays what it is (the loop still runs, about |n| / 1022 passes); a product below the
// normal range rounds to a denormal or zero at each multiplication (so a result that needs two
// roundings can differ from std::ldexp's one: the library's value is the one returned); a
// product that overflows from a finite Y is the FPU's overflow, which the `fpchkerr` after
// the store turns into a t800::RunTimeError ("REAL arithmetic overflow") in the default error
// mode (CompileOptions::error_checks; without the checks the infinity is returned).
//
// As the maths routines call it (dexpfl.occ: DSCALEB (expression, (INT N) + 1)): Y an
// expression on the caller's FPU stack, stored to a temporary of the caller (`ldlp t; fpstnldb`,
// `fpchkerr`), n the INT variable `n_word` plus `n_add` (`ldl N; adc k`), then Y's address
// (`ldlp t`) and the call. The result is on the FPU stack.
t800::Fp<double> dscaleb(t800::Workspace& caller, t800::Fp<double> y, const t800::Int32& n_word, std::int32_t n_add);
// DSCALEB once its arguments are passed (Y's address in A, n in B): from the `call` to the
// `ret`, the result on the FPU stack. For a call from a user program, whose caller passes its
// arguments its own way.
t800::Fp<double> dscaleb_body(t800::Workspace& caller, double y, std::int32_t n);

// ---- DFLOATING.UNPACK (forall/dfunpack.occ, "TA compiler library, V1.3 07/12/92") ----------
// INT, REAL64 FUNCTION DFLOATING.UNPACK (VAL REAL64 Y): n and X with |Y| = X * 2^n, X in
// [1, 2) (the shifts drop Y's sign), for every finite non-zero Y (a denormal is normalised with `norm`). For a zero,
// an infinity or a NaN the routine executes CAUSEERROR (`seterr`) first, which stops the
// processor in every error mode occ21 compiles the library in (HALT: halts; STOP and
// UNIVERSAL: `seterr; stoperr`): a t800::RunTimeError, charged up to the branch's test (the
// stopping instruction is not charged: the run ends there). The values the source assigns after
// it (n = 1024, X = Dundefined.NaN or Y) are never seen on a T800.
struct DUnpacked {
  std::int32_t n;
  double x;
};
// n, X := DFLOATING.UNPACK (Y), as dalogfl.occ calls it: Y a REAL64 of `caller` (a VAL
// parameter by reference: `ldl Y`; a local: `ldlp Y`), X a REAL64 local of `caller` whose
// address is the hidden result pointer (`ldlp X`; the routine stores the two words through it),
// n stored from A (`stl N`) after the return.
void dfloating_unpack(t800::Workspace& caller, const t800::Real64& y, t800::Int32& n, t800::Real64& x);
// The routine once its arguments are passed (the result's address in A, Y's in B): from the
// `call` to the `ret`, n left in A (not stored).
DUnpacked dfloating_unpack_body(t800::Workspace& caller, double y);

// ---- DIEEECOMPARE (forall/ie64comp.occ, "TA compiler library, V1.1 21/02/89") --------------
// INT FUNCTION DIEEECOMPARE (VAL REAL64 X, Y): -1 X < Y, 0 X = Y (+0 = -0), 1 X > Y,
// 2 unordered (either a NaN). DORDERED as `fpordered`, then calls of the T8 REAL64GT and
// REAL64EQ (forall/r64gt.occ, r64eq.occ V1.3: ASM fpgt / fpeq). X a REAL64 of `caller`
// (parameter by reference or local), Y a constant (its address in the constant table: dexpfl.occ's
// DIEEECOMPARE (X, DZero)) or a REAL64 of `caller`. The result is left in A.
int dieee_compare(t800::Workspace& caller, const t800::Real64& x, t800::Const<double> y);
int dieee_compare(t800::Workspace& caller, const t800::Real64& x, const t800::Real64& y);
// The routine once its arguments are passed (X's address in A, Y's in B): `call` to `ret`.
int dieee_compare_body(t800::Workspace& caller, double x, double y);

// order := DIEEECOMPARE (X, DZero) (`stl order`), then `CASE order` over -1, 1, 2 as occ21
// emits it: `ldc -1; ldl order; diff; cj`, `ldc 1; ldl order; diff; cj` (taken to the selection
// that matches), `ldl order; eqc 2; cj; j`. X not finite (the maths routines' DNOTFINITE
// branch), so the order is -1, 1 or 2. The order, stored in `order`; the selected branch's code
// is the caller's.
int dieee_compare_with_zero_case(t800::Workspace& caller, t800::Int32& order, const t800::Real64& x);

}  // namespace t800emu::kernels::inmos_library
