#include "occam_kernels/maths/maths_routines.hpp"

#include <array>

#include "occam_kernels/maths/ieee_recommended.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_dpower.hpp"
#include "occam_kernels/maths/inmos_real32_support.hpp"
#include "occam_kernels/maths/inmos_real64_support.hpp"

namespace t800emu::kernels {

namespace {

// snglmath.lib, then dblmath.lib (KRoC modules/inmoslibs/libsrc/maths, V1.1 27/03/90).
const std::array<MathsRoutine, 36> kRoutines = {{
    {"SIN", "maths/sinfl.occ", &SIN_body},
    {"COS", "maths/cosfl.occ", &COS_body},
    {"ATAN", "maths/atanfl.occ", &ATAN_body},
    {"ASIN", "maths/asinfl.occ", &ASIN_body},
    {"ACOS", "maths/acosfl.occ", &ACOS_body},
    {"EXP", "maths/expfl.occ", &EXP_body},
    {"ALOG", "maths/alogfl.occ", &ALOG_body},
    {"ALOG10", "maths/alogfl.occ", &ALOG10_body},
    {"SINH", "maths/hyperfl.occ", &SINH_body},
    {"COSH", "maths/hyperfl.occ", &COSH_body},
    {"TANH", "maths/hyperfl.occ", &TANH_body},
    {"TAN", "maths/tanfl.occ", &TAN_body},
    {"ATAN2", "maths/atanfl.occ", &ATAN2_body},
    {"POWER", "maths/powfl.occ", &POWER_body},
    {"COPYSIGN", "forall/rcpysign.occ", &COPYSIGN_body},
    {"LOGB", "forall/rlogb.occ", &LOGB_body},
    {"NEXTAFTER", "forall/rnxtaftr.occ", &NEXTAFTER_body},
    {"SCALEB", "forall/rscaleb.occ", &inmos_library::scaleb_body},
    {"DSIN", "maths/dsinfl.occ", &DSIN_body},
    {"DCOS", "maths/dcosfl.occ", &DCOS_body},
    {"DASIN", "maths/dasinfl.occ", &DASIN_body},
    {"DACOS", "maths/dacosfl.occ", &DACOS_body},
    {"DTAN", "maths/dtanfl.occ", &DTAN_body},
    {"DATAN", "maths/datanfl.occ", &DATAN_body},
    {"DATAN2", "maths/datanfl.occ", &DATAN2_body},
    {"DCOPYSIGN", "forall/dcpysign.occ", &DCOPYSIGN_body},
    {"DLOGB", "forall/dlogb.occ", &DLOGB_body},
    {"DNEXTAFTER", "forall/dnxtaftr.occ", &DNEXTAFTER_body},
    {"DEXP", "maths/dexpfl.occ", &DEXP_body},
    {"DALOG", "maths/dalogfl.occ", &DALOG_body},
    {"DALOG10", "maths/dalogfl.occ", &DALOG10_body},
    {"DSINH", "maths/dhyperfl.occ", &DSINH_body},
    {"DCOSH", "maths/dhyperfl.occ", &DCOSH_body},
    {"DTANH", "maths/dhyperfl.occ", &DTANH_body},
    {"DSCALEB", "forall/dscaleb.occ", &inmos_library::dscaleb_body},
    {"DPOWER", "maths/dpowfl.occ", &DPOWER_body},
}};

}  // namespace

bool MathsRoutine::real64() const {
  return std::holds_alternative<Real64Body>(body) || std::holds_alternative<Real64PairBody>(body) ||
         std::holds_alternative<Real64IntBody>(body);
}

std::span<const MathsRoutine> maths_routines() { return kRoutines; }

const MathsRoutine* find_maths_routine(std::string_view name) {
  for (const MathsRoutine& r : kRoutines) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

}  // namespace t800emu::kernels
