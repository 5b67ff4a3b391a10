// The controller's torques (occam_kernels/controller_2dof.cpp, (e1)-(e21)) and the plant's
// inverse dynamics (robot_plant.cpp, ArmDynamics::torque) against an independent reference:
// Orocos KDL's recursive Newton-Euler solver and its joint-space dynamics for the same planar
// 2-link arm.
//
// The KDL chain: two RotZ joints; segment i's tip frame is translated along x by l_i; link 1 has
// mass m1 with its centre of mass d1 along the link and inertia j1 about it, link 2 the loaded
// values m2(), d2(), j2() of (e13)-(e15); gravity is (0, -g, 0), so with the angles measured from
// the x axis gravity torques go with cos q1 and cos (q1 + q2). KDL expresses a segment's inertia in
// its tip frame, so the centre of mass of link i sits at d_i - l_i on that frame's x axis.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "emulator/occam/process.hpp"
#include "emulator/sim/kernel.hpp"
#include "emulator/t800/clock.hpp"
#include "emulator/t800/processor.hpp"
#include "occam_kernels/controllers/controller_2dof.hpp"
#include "occam_kernels/robot/robot_parameters.hpp"
#include "occam_kernels/robot/robot_plant.hpp"

using namespace t800emu;
using kernels::Controller2Dof;
using kernels::ControllerOptions;
using kernels::RobotParameters;
using kernels::TrigPlacement;

namespace {

using Vec2 = std::array<double, 2>;

// Relative tolerances, of the sum of the magnitudes of a joint's inertial, velocity and gravity
// torques (so a torque that nearly cancels is still compared at the precision its terms carry).
constexpr double kReal64Tolerance = 1e-9;
constexpr double kReal32Tolerance = 1e-4;
constexpr double kPlantTolerance = 1e-12;  // ArmDynamics::torque, plain double

constexpr double kPeriod = 1e-3;  // ControllerOptions::period_s, Delta T of (e1)-(e2)

// A controller input: q(k), q(k-1), and the desired position, velocity and acceleration.
struct State {
  Vec2 q, q_old, qd, dqd, ddqd;
};

// Positions over the whole circle, velocities from rest to 15 rad/s, errors in both directions.
const std::vector<State> kStates = {
    {{0.3, 0.6}, {0.3, 0.6}, {0.3, 0.6}, {0.0, 0.0}, {0.0, 0.0}},  // at rest on target: gravity only
    {{0.5, -0.4}, {0.499, -0.398}, {0.6, -0.3}, {1.0, -0.5}, {2.0, 1.0}},
    {{-1.2, 2.0}, {-1.203, 2.002}, {-1.0, 1.8}, {3.0, -2.0}, {-5.0, 4.0}},
    {{2.8, -2.9}, {2.797, -2.895}, {3.0, -3.1}, {-1.5, 2.5}, {0.5, -0.5}},
    {{-3.0, 0.05}, {-2.996, 0.051}, {-2.9, 0.1}, {4.0, 1.0}, {10.0, -10.0}},
    {{1.57, 1.57}, {1.571, 1.569}, {1.5, 1.6}, {0.0, 0.0}, {0.0, 0.0}},
    {{0.0, 3.1}, {0.002, 3.098}, {0.1, 3.0}, {-2.0, 2.0}, {3.0, -3.0}},
    {{0.8, 1.2}, {0.79, 1.215}, {0.7, 1.3}, {10.0, -15.0}, {-20.0, 30.0}},
};

KDL::JntArray joints(const Vec2& v) {
  KDL::JntArray a(2);
  a(0) = v[0];
  a(1) = v[1];
  return a;
}

// The independent reference.
class Oracle {
 public:
  explicit Oracle(const RobotParameters& r) : r_(r) {
    const auto link = [](double m, double l, double d, double j) {
      return KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(l, 0, 0)),
                          KDL::RigidBodyInertia(m, KDL::Vector(d - l, 0, 0), KDL::RotationalInertia(0, 0, j, 0, 0, 0)));
    };
    chain_.addSegment(link(r.m1, r.l1, r.d1, r.j1));
    chain_.addSegment(link(r.m2(), r.l2, r.d2(), r.j2()));
  }

  // tau = H(q) qdd + C(q, qd) qd + g(q) by recursive Newton-Euler, with gravity of magnitude g.
  Vec2 rne(const Vec2& q, const Vec2& qd, const Vec2& qdd, double g) const {
    KDL::ChainIdSolver_RNE solver(chain_, KDL::Vector(0, -g, 0));
    KDL::JntArray tau(2);
    const KDL::Wrenches no_external(chain_.getNrOfSegments(), KDL::Wrench::Zero());
    REQUIRE(solver.CartToJnt(joints(q), joints(qd), joints(qdd), no_external, tau) >= 0);
    return {tau(0), tau(1)};
  }
  Vec2 torque(const Vec2& q, const Vec2& qd, const Vec2& qdd) const { return rne(q, qd, qdd, r_.g); }
  // The sum of the magnitudes of the three parts, per joint: the scale of the rounding errors.
  Vec2 scale(const Vec2& q, const Vec2& qd, const Vec2& qdd) const {
    const Vec2 inertial = rne(q, {0, 0}, qdd, 0), velocity = rne(q, qd, {0, 0}, 0),
               gravity = rne(q, {0, 0}, {0, 0}, r_.g);
    return {std::abs(inertial[0]) + std::abs(velocity[0]) + std::abs(gravity[0]),
            std::abs(inertial[1]) + std::abs(velocity[1]) + std::abs(gravity[1])};
  }
  // Joint-space terms from KDL::ChainDynParam.
  struct Terms {
    double h11, h12, h21, h22;
    Vec2 coriolis;  // C(q, qd) qd
    Vec2 gravity;   // g(q)
  };
  Terms terms(const Vec2& q, const Vec2& qd) const {
    KDL::ChainDynParam dyn(chain_, KDL::Vector(0, -r_.g, 0));
    KDL::JntSpaceInertiaMatrix h(2);
    KDL::JntArray c(2), g(2);
    REQUIRE(dyn.JntToMass(joints(q), h) >= 0);
    REQUIRE(dyn.JntToCoriolis(joints(q), joints(qd), c) >= 0);
    REQUIRE(dyn.JntToGravity(joints(q), g) >= 0);
    return {h(0, 0), h(0, 1), h(1, 0), h(1, 1), {c(0), c(1)}, {g(0), g(1)}};
  }

 private:
  RobotParameters r_;
  KDL::Chain chain_;
};

// What the controller sees of a state in precision F, and the acceleration (e3)-(e4) it should
// command, computed here in double from the same rounded inputs.
template <class F>
struct Inputs {
  Vec2 q, q_old, qd, dqd, ddqd;  // rounded to F
  Vec2 dq, a;                   // (e1)-(e2), (e3)-(e4) in double
};

template <class F>
Inputs<F> inputs_of(const State& s, const RobotParameters& r) {
  const auto rd = [](const Vec2& v) { return Vec2{static_cast<F>(v[0]), static_cast<F>(v[1])}; };
  Inputs<F> in{rd(s.q), rd(s.q_old), rd(s.qd), rd(s.dqd), rd(s.ddqd), {}, {}};
  const Vec2 kp{r.kp1, r.kp2}, kv{r.kv1, r.kv2};
  for (int i = 0; i < 2; ++i) {
    in.dq[i] = (in.q[i] - in.q_old[i]) / kPeriod;
    in.a[i] = in.ddqd[i] - kv[i] * (in.dq[i] - in.dqd[i]) - kp[i] * (in.q[i] - in.qd[i]);
  }
  return in;
}

struct Machine {
  sim::Kernel kernel;
  t800::Processor cpu{kernel, "cpu", t800::Clock::mhz20()};
  occam::Process& p = cpu.create("controller", occam::Priority::high);
};

// Runs the four levels of the controller once on a state; returns the controller for inspection.
template <class F>
struct Run {
  Machine m;
  Controller2Dof<F> c;
  Run(const State& s, const RobotParameters& r, const ControllerOptions& o) : c(m.p, t800::MemoryConfig{}, r, o) {
    const auto in = inputs_of<F>(s, r);
    c.take_sample({static_cast<F>(in.q[0]), static_cast<F>(in.q[1]), static_cast<F>(in.qd[0]),
                   static_cast<F>(in.qd[1]), static_cast<F>(in.dqd[0]), static_cast<F>(in.dqd[1]),
                   static_cast<F>(in.ddqd[0]), static_cast<F>(in.ddqd[1])});
    c.q1_old.preset(static_cast<F>(in.q_old[0]));
    c.q2_old.preset(static_cast<F>(in.q_old[1]));
    c.level1();
    c.level2();
    c.level3();
    c.level4();
  }
  Vec2 tau() const {
    const auto t = c.torques();
    return {static_cast<double>(t.tau1), static_cast<double>(t.tau2)};
  }
};

ControllerOptions options(kernels::Precision p, TrigPlacement trig, bool variables) {
  ControllerOptions o;
  o.precision = p;
  o.trig = trig;
  o.parameters_as_variables = variables;
  o.period_s = kPeriod;
  return o;
}

std::string describe(const ControllerOptions& o) {
  return std::string(kernels::to_string(o.precision)) + ", trig " + kernels::to_string(o.trig) + ", parameters " +
         (o.parameters_as_variables ? "variables" : "VAL");
}

template <class F>
void check_torques_against_kdl(double tolerance) {
  const RobotParameters r;
  const Oracle oracle(r);
  const auto precision = std::is_same_v<F, float> ? kernels::Precision::real32 : kernels::Precision::real64;
  for (const TrigPlacement trig : {TrigPlacement::once, TrigPlacement::where_written}) {
    for (const bool variables : {false, true}) {
      const ControllerOptions o = options(precision, trig, variables);
      for (std::size_t k = 0; k < kStates.size(); ++k) {
        const auto in = inputs_of<F>(kStates[k], r);
        const Vec2 ref = oracle.torque(in.q, in.dq, in.a), scale = oracle.scale(in.q, in.dq, in.a);
        const Run<F> run(kStates[k], r, o);
        const Vec2 tau = run.tau();
        INFO(describe(o) << ", state " << k << ": tau = (" << tau[0] << ", " << tau[1] << "), KDL (" << ref[0]
                         << ", " << ref[1] << "), scale (" << scale[0] << ", " << scale[1] << ")");
        CHECK(std::abs(tau[0] - ref[0]) <= tolerance * scale[0]);
        CHECK(std::abs(tau[1] - ref[1]) <= tolerance * scale[1]);
      }
    }
  }
}

template <class F>
void check_levels_against_kdl(double tolerance) {
  const RobotParameters r;
  const Oracle oracle(r);
  const auto precision = std::is_same_v<F, float> ? kernels::Precision::real32 : kernels::Precision::real64;
  const ControllerOptions o = options(precision, TrigPlacement::once, false);
  for (std::size_t k = 0; k < kStates.size(); ++k) {
    const auto in = inputs_of<F>(kStates[k], r);
    const Oracle::Terms t = oracle.terms(in.q, in.dq);
    const Run<F> run(kStates[k], r, o);
    const auto& c = run.c;
    const auto close = [tolerance](double got, double want, double scale) {
      return std::abs(got - want) <= tolerance * std::max(std::abs(want), scale);
    };
    const double h_scale = std::abs(t.h11);
    INFO(describe(o) << ", state " << k);
    // Level 1: dq (e1)-(e2), H (e5)-(e7), g2 (e12)
    CHECK(close(c.dq1.value(), in.dq[0], 1.0));
    CHECK(close(c.dq2.value(), in.dq[1], 1.0));
    CHECK(close(c.h11.value(), t.h11, h_scale));
    CHECK(close(c.h12.value(), t.h12, h_scale));
    CHECK(close(c.h21.value(), t.h21, h_scale));
    CHECK(close(c.h22.value(), t.h22, h_scale));
    // Level 2: a (e3)-(e4), g1 (e11)
    CHECK(close(c.a1.value(), in.a[0], 1.0));
    CHECK(close(c.a2.value(), in.a[1], 1.0));
    const double g_scale = std::abs(t.gravity[0]) + std::abs(t.gravity[1]);
    CHECK(close(c.g1.value(), t.gravity[0], g_scale));
    CHECK(close(c.g2.value(), t.gravity[1], g_scale));
    // Level 3: H a (e16)-(e17) and C(q, dq) dq (e18)-(e19)
    const Vec2 ha{t.h11 * in.a[0] + t.h12 * in.a[1], t.h21 * in.a[0] + t.h22 * in.a[1]};
    CHECK(close(c.A1.value(), ha[0], std::abs(t.h11 * in.a[0]) + std::abs(t.h12 * in.a[1])));
    CHECK(close(c.A2.value(), ha[1], std::abs(t.h21 * in.a[0]) + std::abs(t.h22 * in.a[1])));
    const double c_scale = std::abs(t.coriolis[0]) + std::abs(t.coriolis[1]) + 1e-3;
    CHECK(close(c.B1.value(), t.coriolis[0], c_scale));
    CHECK(close(c.B2.value(), t.coriolis[1], c_scale));
  }
}

template <class F>
void check_readings_agree(double tolerance) {
  const RobotParameters r;
  const Oracle oracle(r);
  const auto precision = std::is_same_v<F, float> ? kernels::Precision::real32 : kernels::Precision::real64;
  const ControllerOptions base = options(precision, TrigPlacement::once, false);
  for (std::size_t k = 0; k < kStates.size(); ++k) {
    const auto in = inputs_of<F>(kStates[k], r);
    const Vec2 scale = oracle.scale(in.q, in.dq, in.a);
    const Vec2 want = Run<F>(kStates[k], r, base).tau();
    for (const ControllerOptions& o : {options(precision, TrigPlacement::where_written, false),
                                       options(precision, TrigPlacement::once, true),
                                       options(precision, TrigPlacement::where_written, true)}) {
      const Vec2 got = Run<F>(kStates[k], r, o).tau();
      INFO(describe(o) << " vs " << describe(base) << ", state " << k);
      CHECK(std::abs(got[0] - want[0]) <= tolerance * scale[0]);
      CHECK(std::abs(got[1] - want[1]) <= tolerance * scale[1]);
    }
  }
}

}  // namespace

TEST_CASE("the KDL reference reproduces the textbook 2-link torques", "[kernels][kdl]") {
  // A sanity check of the oracle's set-up, from the closed form at q = 0 at rest:
  // tau2 = m2 d2 g, tau1 = (m1 d1 + m2 l1) g + m2 d2 g.
  const RobotParameters r;
  const Oracle oracle(r);
  const Vec2 t = oracle.torque({0, 0}, {0, 0}, {0, 0});
  CHECK(t[1] == Approx(r.m2() * r.d2() * r.g).epsilon(1e-12));
  CHECK(t[0] == Approx((r.m1 * r.d1 + r.m2() * r.l1) * r.g + r.m2() * r.d2() * r.g).epsilon(1e-12));
  // Pointing straight up, gravity gives no torque.
  const Vec2 up = oracle.torque({std::acos(0.0), 0}, {0, 0}, {0, 0});
  CHECK(std::abs(up[0]) < 1e-12);
  CHECK(std::abs(up[1]) < 1e-12);
}

TEST_CASE("REAL64 controller torques match KDL's inverse dynamics", "[kernels][kdl][real64]") {
  check_torques_against_kdl<double>(kReal64Tolerance);
}

TEST_CASE("REAL32 controller torques match KDL's inverse dynamics", "[kernels][kdl][real32]") {
  check_torques_against_kdl<float>(kReal32Tolerance);
}

TEST_CASE("REAL64 controller level values match KDL's H, C qd and g", "[kernels][kdl][real64]") {
  check_levels_against_kdl<double>(kReal64Tolerance);
}

TEST_CASE("REAL32 controller level values match KDL's H, C qd and g", "[kernels][kdl][real32]") {
  check_levels_against_kdl<float>(kReal32Tolerance);
}

// The readings change what is computed where, not what is computed: the same library calls on
// the same arguments, the same products of the same (rounded) parameters.
TEST_CASE("trig where-written and parameters as variables give the same torques (REAL64)", "[kernels][real64]") {
  check_readings_agree<double>(1e-14);
}

TEST_CASE("trig where-written and parameters as variables give the same torques (REAL32)", "[kernels][real32]") {
  check_readings_agree<float>(1e-6);
}

TEST_CASE("ArmDynamics::torque matches KDL's inverse dynamics", "[kernels][kdl][plant]") {
  const RobotParameters r;
  const Oracle oracle(r);
  const kernels::ArmDynamics arm{r};
  for (std::size_t k = 0; k < kStates.size(); ++k) {
    const auto in = inputs_of<double>(kStates[k], r);
    const Vec2 ref = oracle.torque(in.q, in.dq, in.a), scale = oracle.scale(in.q, in.dq, in.a);
    const Vec2 tau = arm.torque(in.q, in.dq, in.a);
    INFO("state " << k);
    CHECK(std::abs(tau[0] - ref[0]) <= kPlantTolerance * scale[0]);
    CHECK(std::abs(tau[1] - ref[1]) <= kPlantTolerance * scale[1]);
  }
}

TEST_CASE("ArmDynamics::torque matches KDL with other robot parameters", "[kernels][kdl][plant]") {
  RobotParameters r;
  r.m1 = 3.5, r.l1 = 0.8, r.d1 = 0.3, r.j1 = 0.05, r.mL2 = 2.0, r.l2 = 0.6, r.dL2 = 0.35, r.jL2 = 0.02;
  r.M = 4.0, r.I = 0.01, r.g = 9.80665;
  const Oracle oracle(r);
  const kernels::ArmDynamics arm{r};
  for (std::size_t k = 0; k < kStates.size(); ++k) {
    const auto in = inputs_of<double>(kStates[k], r);
    const Vec2 ref = oracle.torque(in.q, in.dq, in.a), scale = oracle.scale(in.q, in.dq, in.a);
    const Vec2 tau = arm.torque(in.q, in.dq, in.a);
    INFO("state " << k);
    CHECK(std::abs(tau[0] - ref[0]) <= kPlantTolerance * scale[0]);
    CHECK(std::abs(tau[1] - ref[1]) <= kPlantTolerance * scale[1]);
  }
}

TEST_CASE("REAL64 controller torques match KDL with other robot parameters", "[kernels][kdl][real64]") {
  RobotParameters r;
  r.m1 = 3.5, r.l1 = 0.8, r.d1 = 0.3, r.j1 = 0.05, r.mL2 = 2.0, r.l2 = 0.6, r.dL2 = 0.35, r.jL2 = 0.02;
  r.M = 4.0, r.I = 0.01, r.g = 9.80665, r.kp1 = 100, r.kp2 = 250, r.kv1 = 20, r.kv2 = 30;
  const Oracle oracle(r);
  const ControllerOptions o = options(kernels::Precision::real64, TrigPlacement::once, false);
  for (std::size_t k = 0; k < kStates.size(); ++k) {
    const auto in = inputs_of<double>(kStates[k], r);
    const Vec2 ref = oracle.torque(in.q, in.dq, in.a), scale = oracle.scale(in.q, in.dq, in.a);
    const Vec2 tau = Run<double>(kStates[k], r, o).tau();
    INFO("state " << k);
    CHECK(std::abs(tau[0] - ref[0]) <= kReal64Tolerance * scale[0]);
    CHECK(std::abs(tau[1] - ref[1]) <= kReal64Tolerance * scale[1]);
  }
}
