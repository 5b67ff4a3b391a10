// The robot simulator (issue 12, parts 1-3) against computations written here from
// ../shared/reference/robots.md, not from the emulator's robot models or controllers: the
// closed-form 2-link dynamics of its sections 1 and 2, a reference RK4 at a quarter of the
// plant's step, and the control laws as the controllers document them (docs/kernels.md).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include <fmt/format.h>

#include "emulator/net/topology.hpp"
#include "occam_kernels/robot/rigid_body_dynamics.hpp"
#include "occam_kernels/robot/robot_model.hpp"
#include "occam_kernels/robot/robot_simulator.hpp"
#include "occam_kernels/robot/trajectory.hpp"
#include "tests/support/shipped_session.hpp"

using namespace t800emu;

namespace {

constexpr double kPi = std::numbers::pi;
using V2 = std::array<double, 2>;

// robots.md section 1, Spong-Vidyasagar: M, C qdot and g from the parameter table.
struct SpongArm {
  double m1, m2, l1, lc1, lc2, i1, i2, g;
  bool from_vertical;  // angles from the downward vertical (gravity terms in sin), else from the horizontal (cos)
  void terms(V2 q, V2 qd, double m[3], V2& bias) const {
    const double c2 = std::cos(q[1]);
    m[0] = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + i1 + i2;
    m[1] = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
    m[2] = m2 * lc2 * lc2 + i2;
    const double h = -m2 * l1 * lc2 * std::sin(q[1]);
    const auto G = [&](double x) { return from_vertical ? std::sin(x) : std::cos(x); };
    const double g2 = m2 * lc2 * g * G(q[0] + q[1]);
    const double g1 = (m1 * lc1 + m2 * l1) * g * G(q[0]) + g2;
    bias = {h * qd[1] * qd[0] + h * (qd[0] + qd[1]) * qd[1] + g1, -h * qd[0] * qd[0] + g2};
  }
  double energy(V2 q, V2 qd) const {
    double m[3];
    V2 bias;
    terms(q, qd, m, bias);
    const double kinetic = 0.5 * (m[0] * qd[0] * qd[0] + 2 * m[1] * qd[0] * qd[1] + m[2] * qd[1] * qd[1]);
    // Heights: from the horizontal, y = l sin; from the downward vertical, -l cos.
    const auto height = [&](double x) { return from_vertical ? -std::cos(x) : std::sin(x); };
    const double potential = g * (m1 * lc1 * height(q[0]) + m2 * (l1 * height(q[0]) + lc2 * height(q[0] + q[1])));
    return kinetic + potential;
  }
};

// robots.md section 2: Slotine and Li's arm in a1..a4, no gravity.
struct SlotineLiArm {
  double a1, a2, a3, a4;
  SlotineLiArm() {
    const double m1 = 1, l1 = 1, lc1 = 0.5, i1 = 0.12, me = 2, lce = 0.6, ie = 0.25, de = 30 * kPi / 180;
    a1 = i1 + m1 * lc1 * lc1 + ie + me * lce * lce + me * l1 * l1;
    a2 = ie + me * lce * lce;
    a3 = me * l1 * lce * std::cos(de);
    a4 = me * l1 * lce * std::sin(de);
  }
  void terms(V2 q, V2 qd, double m[3], V2& bias) const {
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    m[0] = a1 + 2 * a3 * c2 + 2 * a4 * s2;
    m[1] = a2 + a3 * c2 + a4 * s2;
    m[2] = a2;
    const double h = a3 * s2 - a4 * c2;
    bias = {-h * qd[1] * qd[0] - h * (qd[0] + qd[1]) * qd[1], h * qd[0] * qd[0]};
  }
};

const SpongArm kCicese{23.902, 3.880, 0.45, 0.091, 0.048, 1.266, 0.093, 9.81, true};
const SpongArm kTwoLink{1, 1, 1, 0.5, 0.5, 0, 0, 9.8, false};

template <class Arm>
V2 acceleration(const Arm& arm, V2 q, V2 qd, V2 tau) {
  double m[3];
  V2 bias;
  arm.terms(q, qd, m, bias);
  const double r1 = tau[0] - bias[0], r2 = tau[1] - bias[1], det = m[0] * m[2] - m[1] * m[1];
  return {(m[2] * r1 - m[1] * r2) / det, (m[0] * r2 - m[1] * r1) / det};
}

template <class Arm>
void rk4(const Arm& arm, V2& q, V2& qd, V2 tau, double h) {
  const auto add = [](V2 a, V2 b, double s) { return V2{a[0] + s * b[0], a[1] + s * b[1]}; };
  const V2 k1 = acceleration(arm, q, qd, tau);
  const V2 q2 = add(q, qd, h / 2), v2 = add(qd, k1, h / 2);
  const V2 k2 = acceleration(arm, q2, v2, tau);
  const V2 q3 = add(q, v2, h / 2), v3 = add(qd, k2, h / 2);
  const V2 k3 = acceleration(arm, q3, v3, tau);
  const V2 q4 = add(q, v3, h), v4 = add(qd, k3, h);
  const V2 k4 = acceleration(arm, q4, v4, tau);
  for (int j = 0; j < 2; ++j) {
    q[j] += h / 6 * (qd[j] + 2 * v2[j] + 2 * v3[j] + v4[j]);
    qd[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
}

struct Desired {
  V2 q, qd, qdd;
};
using TrajectoryFn = Desired (*)(double);

// Kelly's benchmark and Example 9.2, written out again from robots.md.
Desired kelly(double t) {
  const double b[2] = {kPi / 4, kPi / 3}, c[2] = {kPi / 9, kPi / 6}, w[2] = {2, 1}, al[2] = {2.0, 1.8};
  Desired d{};
  for (int i = 0; i < 2; ++i) {
    const double x = std::exp(-al[i] * t * t * t), e = 1 - x;
    const double de = 3 * al[i] * t * t * x, dde = 6 * al[i] * t * x - 9 * al[i] * al[i] * std::pow(t, 4) * x;
    const double f = b[i] + c[i] * std::sin(w[i] * t), df = c[i] * w[i] * std::cos(w[i] * t), ddf = -c[i] * w[i] * w[i] * std::sin(w[i] * t);
    d.q[i] = f * e;
    d.qd[i] = df * e + f * de;
    d.qdd[i] = ddf * e + 2 * df * de + f * dde;
  }
  return d;
}
Desired example_9_2(double t) {
  const double a[2] = {30 * kPi / 180, 45 * kPi / 180}, w = 2 * kPi;
  Desired d{};
  for (int i = 0; i < 2; ++i) {
    d.q[i] = a[i] * (1 - std::cos(w * t));
    d.qd[i] = a[i] * w * std::sin(w * t);
    d.qdd[i] = a[i] * w * w * std::cos(w * t);
  }
  return d;
}

struct Outcome {
  V2 rms{}, max{}, last_tau{};
};

// The textbook loop: sample k at k T (q exact), the velocity differenced (q(k) - q(k-1)) / T with
// q(-1) = q(0), the torque held over the period. The error is read every 0.1 ms (the plant's
// metric grid), the arm integrated at a quarter of that.
template <class Arm, class Law>
Outcome closed_loop(const Arm& arm, Law law, TrajectoryFn want, int periods, double period) {
  const double grid = 1e-4;
  const int per_period = static_cast<int>(std::lround(period / grid)), sub = 4;
  V2 q = want(0).q, qd{0, 0}, q_old = q;
  Outcome out;
  V2 sum2{0, 0};
  for (int k = 0; k < periods; ++k) {
    const Desired d = want(k * period);
    const V2 dq{(q[0] - q_old[0]) / period, (q[1] - q_old[1]) / period};
    q_old = q;
    out.last_tau = law(q, dq, d);
    for (int g = 0; g < per_period; ++g) {
      for (int s = 0; s < sub; ++s) rk4(arm, q, qd, out.last_tau, grid / sub);
      const Desired now = want(k * period + (g + 1) * grid);
      for (int j = 0; j < 2; ++j) {
        const double e = std::abs(q[j] - now.q[j]);
        sum2[j] += e * e * grid;
        out.max[j] = std::max(out.max[j], e);
      }
    }
  }
  for (int j = 0; j < 2; ++j) out.rms[j] = std::sqrt(sum2[j] / (periods * period));
  return out;
}

// Slotine and Li's adaptive law as docs/kernels.md gives it (robots.md section 2's regressor):
// s = e' + lambda e, qdot_r = qdot_d - lambda e, qddot_r = qddot_d - lambda e', tau = Y a - K_D s,
// a := a - T Gamma Y^T s, e = q - q_d, the torque from the estimates before the update.
struct AdaptiveLaw {
  double lambda = 20, kd = 100, period = 1e-3;
  std::array<double, 4> gamma{0.03, 0.05, 0.1, 0.3};
  std::array<double, 4> a{0, 0, 0, 0};
  V2 operator()(V2 q, V2 dq, const Desired& d) {
    const V2 e{q[0] - d.q[0], q[1] - d.q[1]}, ed{dq[0] - d.qd[0], dq[1] - d.qd[1]};
    const V2 s{ed[0] + lambda * e[0], ed[1] + lambda * e[1]};
    const V2 vr{d.qd[0] - lambda * e[0], d.qd[1] - lambda * e[1]}, ar{d.qdd[0] - lambda * ed[0], d.qdd[1] - lambda * ed[1]};
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    const double mix = dq[1] * vr[0] + dq[0] * vr[1] + dq[1] * vr[1];
    const double y[2][4] = {{ar[0], ar[1], (2 * ar[0] + ar[1]) * c2 - mix * s2, (2 * ar[0] + ar[1]) * s2 + mix * c2},
                            {0, ar[0] + ar[1], ar[0] * c2 + dq[0] * vr[0] * s2, ar[0] * s2 - dq[0] * vr[0] * c2}};
    V2 tau{};
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 4; ++i) tau[j] += y[j][i] * a[i];
      tau[j] -= kd * s[j];
    }
    for (int i = 0; i < 4; ++i) a[i] -= period * gamma[i] * (y[0][i] * s[0] + y[1][i] * s[1]);
    return tau;
  }
};

// Computed torque, eq. 8: tau = M(q) (qddot_d - kv (qdot - qdot_d) - kp (q - q_d)) + C(q, qdot) qdot + g(q).
struct ComputedTorque {
  const SpongArm* arm;
  double kp = 400, kv = 40;
  V2 operator()(V2 q, V2 dq, const Desired& d) const {
    const V2 acc{d.qdd[0] - kv * (dq[0] - d.qd[0]) - kp * (q[0] - d.q[0]), d.qdd[1] - kv * (dq[1] - d.qd[1]) - kp * (q[1] - d.q[1])};
    double m[3];
    V2 bias;
    arm->terms(q, dq, m, bias);
    return {m[0] * acc[0] + m[1] * acc[1] + bias[0], m[1] * acc[0] + m[2] * acc[1] + bias[1]};
  }
};

const char* kSingleTop = "NODE cpu : T800 SPEED 20 MEMORY onchip\nPROGRAM single\nPLACE controller ON cpu PRIORITY high\n";

report::RunSummary emulate(std::vector<program::ParameterSetting> settings) {
  return test::run(net::parse_topology(kSingleTop, "plant-test.top"), std::move(settings));
}

double metric(const report::RunSummary& r, const std::string& key) {
  for (const auto& m : r.metrics) {
    if (m.key == key) return m.value;
  }
  FAIL("no metric " << key);
  return 0;
}

// The emulator against the reference: 1e-12 rad on the RMS and worst errors, 1e-9 N m on the
// last torques. Both integrators are RK4, the reference at a quarter of the step (their
// difference, O(h^4) on this smooth loop, is below 1e-13 rad), and the controllers compute in
// REAL64 in another order and with the INMOS DCOS/DSIN; measured differences are about 1e-14 rad
// and 1e-11 N m after 2000-3000 closed-loop periods.
void check_against(const report::RunSummary& r, const Outcome& ref) {
  for (int j = 0; j < 2; ++j) {
    const std::string i = std::to_string(j + 1);
    CAPTURE(j + 1, ref.rms[j], ref.max[j], ref.last_tau[j]);
    CHECK(metric(r, "rms_error_" + i + "_rad") == Approx(ref.rms[j]).epsilon(0).margin(1e-12));
    CHECK(metric(r, "max_error_" + i + "_rad") == Approx(ref.max[j]).epsilon(0).margin(1e-12));
    REQUIRE(r.last_outputs.size() == 2);
    CHECK(r.last_outputs[static_cast<std::size_t>(j)] == Approx(ref.last_tau[j]).epsilon(0).margin(1e-9));
  }
}

}  // namespace

TEST_CASE("ideal timing reproduces Slotine and Li's Example 9.2, adaptive and PD only", "[plant][reference]") {
  const SlotineLiArm arm;
  for (const double scale : {1.0, 0.0}) {  // gamma.scale = 0: the estimates stay 0, tau = -K_D s (PD)
    CAPTURE(scale);
    AdaptiveLaw law;
    for (double& g : law.gamma) g *= scale;
    const Outcome ref = closed_loop(arm, law, example_9_2, 3000, 1e-3);
    const report::RunSummary r = emulate({test::setting("controller", "adaptive"), test::setting("robot", "slotine-li"),
                                          test::setting("precision", "REAL64"), test::setting("periods", "3000"),
                                          test::setting("gamma.scale", scale == 1.0 ? "1" : "0"), test::setting("trajectory", "slotine-li"),
                                          test::setting("plant.timing", "ideal")});
    check_against(r, ref);
    if (scale == 0.0) {
      // The adaptation helps: the PD-only loop tracks worse (Slotine and Li's Figures 9.3-9.4).
      AdaptiveLaw adaptive;
      const Outcome with = closed_loop(arm, adaptive, example_9_2, 3000, 1e-3);
      CHECK(ref.rms[0] > with.rms[0]);
      CHECK(ref.rms[1] > with.rms[1]);
    }
  }
}

TEST_CASE("ideal timing reproduces Kelly's benchmark on the CICESE arm under computed torque", "[plant][reference]") {
  const Outcome ref = closed_loop(kCicese, ComputedTorque{&kCicese}, kelly, 2000, 1e-3);
  for (const char* kernel : {"newton-euler", "closed-form"}) {
    CAPTURE(kernel);
    const report::RunSummary r = emulate({test::setting("controller", "computed-torque"), test::setting("robot", "cicese"),
                                          test::setting("kernel", kernel), test::setting("precision", "REAL64"),
                                          test::setting("periods", "2000"), test::setting("trajectory", "kelly"),
                                          test::setting("plant.timing", "ideal")});
    check_against(r, ref);
  }
}

TEST_CASE("with zero torque and no friction the plant conserves energy", "[plant][energy]") {
  // 3 s of the free double pendulum from rest at the trajectory's start; the energy written
  // here from robots.md's table. RK4 at 0.1 ms keeps it to 1e-9 of m g l (measured drift is
  // orders of magnitude below; the tolerance leaves room for other libms).
  struct Case {
    const char* robot;
    const SpongArm* arm;
    double scale;  // J: the arm's m g l
  };
  for (const Case& c : {Case{"twolink", &kTwoLink, 2 * 9.8}, Case{"cicese", &kCicese, 27.8 * 9.81 * 0.45}}) {
    CAPTURE(c.robot);
    const kernels::RobotModel model = kernels::robot_model(c.robot);
    kernels::RobotSimulator plant(model, kernels::sine_trajectory({1.2, -0.7}, {0, 0}, {0, 0}), kernels::PlantOptions{});
    const double zero[2] = {0, 0};
    plant.hold(zero);
    const double e0 = c.arm->energy({plant.q()[0], plant.q()[1]}, {plant.qd()[0], plant.qd()[1]});
    double fastest = 0;
    for (int ms = 1; ms <= 3000; ++ms) {
      plant.advance_to(sim::Time::at(sim::Duration::ns(1'000'000LL * ms)));
      fastest = std::max(fastest, std::abs(plant.qd()[1]));
      const double e = c.arm->energy({plant.q()[0], plant.q()[1]}, {plant.qd()[0], plant.qd()[1]});
      REQUIRE(std::abs(e - e0) < 1e-9 * c.scale);
    }
    CHECK(fastest > 1.0);  // it did swing
  }
}

TEST_CASE("the planar closed form is the general dynamics, with a payload and a mass scale", "[plant][dynamics]") {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> angle(-kPi, kPi), speed(-3, 3), torque(-20, 20);
  for (const char* name : {"paper", "twolink", "cicese", "slotine-li"}) {
    for (const double payload : {0.0, 1.5}) {
      CAPTURE(name, payload);
      const kernels::RobotModel m = kernels::plant_model(kernels::robot_model(name), payload, 1.3);
      REQUIRE(kernels::PlanarArm::applies(m));
      const kernels::PlanarArm arm(m);
      for (int i = 0; i < 50; ++i) {
        const double q[2] = {angle(rng), angle(rng)}, qd[2] = {speed(rng), speed(rng)}, tau[2] = {torque(rng), torque(rng)};
        double fast[2];
        arm.acceleration(q, qd, tau, fast);
        const auto general = kernels::forward_dynamics(m, q, qd, tau);
        CHECK(fast[0] == Approx(general[0]).epsilon(0).margin(1e-10));
        CHECK(fast[1] == Approx(general[1]).epsilon(0).margin(1e-10));
      }
    }
  }
  // TwoLink with 1 kg at the tip: link 2 becomes m2 = 2, lc2 = 0.75, I2 = 2 x 1 x 0.25^2 = 0.125.
  const kernels::RobotModel loaded = kernels::plant_model(kernels::twolink(), 1.0, 1.0);
  const SpongArm by_hand{1, 2, 1, 0.5, 0.75, 0, 0.125, 9.8, false};
  const double q[2] = {0.4, -1.1};
  const auto mass = kernels::mass_matrix(loaded, q);
  double m[3];
  V2 bias;
  by_hand.terms({q[0], q[1]}, {0, 0}, m, bias);
  CHECK(mass[0] == Approx(m[0]).epsilon(0).margin(1e-12));
  CHECK(mass[1] == Approx(m[1]).epsilon(0).margin(1e-12));
  CHECK(mass[3] == Approx(m[2]).epsilon(0).margin(1e-12));
}

TEST_CASE("tracking error grows with the mapping's latency", "[plant][latency]") {
  // The paper's controller on one CPU (140 us), on farm3 (893 us) and on farm7 (1.12 ms, past
  // the 1 ms period: the master reads each sample late and skips some): the RMS error over both
  // joints after the first 0.3 s, where the start's transient has died out.
  double last_latency = 0, last_error = 0;
  for (const char* file : {"single.top", "farm3.top", "farm7.top"}) {
    CAPTURE(file);
    const report::RunSummary r = test::run(net::load_topology(std::string(T800EMU_TOPOLOGY_DIR) + "/" + file),
                                           {test::setting("metrics.from.s", "0.3")});
    const double e1 = metric(r, "rms_error_1_rad"), e2 = metric(r, "rms_error_2_rad");
    const double error = std::sqrt(e1 * e1 + e2 * e2);
    CAPTURE(r.latency_p50_us, error);
    CHECK(r.latency_p50_us > last_latency);
    CHECK(metric(r, "robot_latency_p50_us") >= r.latency_p50_us);
    CHECK(error > last_error * 1.02);
    last_latency = r.latency_p50_us;
    last_error = error;
  }
}

TEST_CASE("a torque acts from the instant it arrives, not from its sample's", "[plant][timing]") {
  // The same run with ideal and emulated timing: the emulated robot gets each torque 141 us
  // late (the single CPU's latency), so its path differs, but not by much.
  const report::RunSummary ideal = emulate({test::setting("plant.timing", "ideal"), test::setting("periods", "500")});
  const report::RunSummary late = emulate({test::setting("periods", "500")});
  CHECK(ideal.output_hash != late.output_hash);
  CHECK(metric(late, "robot_latency_max_us") == Approx(late.latency_worst_us + 1.0).epsilon(0).margin(1e-6));  // the timer wakes 1 us after k T
  CHECK(metric(late, "samples_skipped") == 0);
  CHECK(metric(late, "rms_error_1_rad") == Approx(metric(ideal, "rms_error_1_rad")).epsilon(0.2));
}

TEST_CASE("sensor noise and encoder counts are seeded and change the run", "[plant][sensors]") {
  const auto with = [](std::vector<program::ParameterSetting> extra) {
    std::vector<program::ParameterSetting> s{test::setting("periods", "300")};
    s.insert(s.end(), extra.begin(), extra.end());
    return emulate(s);
  };
  const report::RunSummary clean = with({});
  const report::RunSummary a = with({test::setting("sensor.noise.rad", "1e-4"), test::setting("plant.seed", "7")});
  const report::RunSummary b = with({test::setting("sensor.noise.rad", "1e-4"), test::setting("plant.seed", "7")});
  const report::RunSummary c = with({test::setting("sensor.noise.rad", "1e-4"), test::setting("plant.seed", "8")});
  CHECK(a.output_hash == b.output_hash);
  CHECK(a.output_hash != c.output_hash);
  CHECK(a.output_hash != clean.output_hash);
  // Differenced noise of 1e-4 rad over 1 ms is 0.14 rad/s of velocity noise: the torque chatters.
  CHECK(metric(a, "torque_tv_1_nm") > 2 * metric(clean, "torque_tv_1_nm"));
  const report::RunSummary coarse = with({test::setting("sensor.encoder.counts", "4096")});
  CHECK(coarse.output_hash != clean.output_hash);
}

TEST_CASE("a torque limit saturates and is counted", "[plant][saturation]") {
  const report::RunSummary r = emulate({test::setting("periods", "300"), test::setting("plant.torque.limit", "150")});
  CHECK(metric(r, "peak_torque_1_nm") == Approx(150));
  CHECK(metric(r, "saturation_share") > 0);
  CHECK(metric(r, "saturation_share") < 1);
  const report::RunSummary free = emulate({test::setting("periods", "300")});
  CHECK(metric(free, "saturation_share") == 0);
  CHECK(metric(free, "peak_torque_1_nm") > 150);
}

TEST_CASE("a payload and a mass scale the controller does not know worsen the tracking", "[plant][mismatch]") {
  const auto error = [](const char* name, const char* value) {
    const report::RunSummary r = emulate({test::setting("periods", "1000"), test::setting("metrics.from.s", "0.3"), test::setting(name, value)});
    return metric(r, "rms_error_2_rad");
  };
  const double base = error("plant.payload.kg", "0");
  CHECK(error("plant.payload.kg", "2") > 1.5 * base);
  CHECK(error("plant.mass.scale", "1.5") > 1.5 * base);
  CHECK(error("plant.friction.viscous", "5") > 1.5 * base);
}

TEST_CASE("the trajectories' derivatives are their derivatives", "[plant][trajectory]") {
  const auto check = [](const kernels::Trajectory& t, double from, double to) {
    const double h = 1e-5;
    for (double x = from; x <= to; x += (to - from) / 37) {
      double q[2], qd[2], qdd[2], qp[2], qdp[2], qddp[2], qm[2], qdm[2], qddm[2];
      t.at(x, q, qd, qdd);
      t.at(x + h, qp, qdp, qddp);
      t.at(x - h, qm, qdm, qddm);
      for (int j = 0; j < 2; ++j) {
        CHECK(qd[j] == Approx((qp[j] - qm[j]) / (2 * h)).epsilon(0).margin(1e-6));
        CHECK(qdd[j] == Approx((qdp[j] - qdm[j]) / (2 * h)).epsilon(0).margin(1e-5));
      }
    }
  };
  check(*kernels::kelly_trajectory(), 0.01, 5);
  check(*kernels::slotine_li_trajectory(), 0, 3);
  check(*kernels::quintic_trajectory({0.1, -0.2}, {1.0, 0.4}, 1.5), 0.01, 1.49);
  double q[2], qd[2], qdd[2];
  kernels::quintic_trajectory({0.1, -0.2}, {1.0, 0.4}, 1.5)->at(1.5, q, qd, qdd);
  CHECK(q[0] == Approx(1.0));
  CHECK(qd[0] == 0);
  kernels::kelly_trajectory()->at(0, q, qd, qdd);
  CHECK(q[0] == 0);
  CHECK(qd[1] == 0);
}

namespace {
std::string write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("t800emu-plant-" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}
}  // namespace

TEST_CASE("a CSV trajectory interpolates its knots, deriving what it lacks", "[plant][trajectory][csv]") {
  // Knots of q = sin(t), 2 cos(t) every 50 ms: q only (the natural spline), with qdot (cubic
  // Hermite) and with qddot too (quintic Hermite). Interpolation errors of a smooth function at
  // h = 0.05: the spline's and the cubic's O(h^4) in q, the quintic's O(h^6).
  for (const int columns : {1, 2, 3}) {
    CAPTURE(columns);
    std::string text = "t,q1,q2\n";
    for (int i = 0; i <= 60; ++i) {
      const double t = 0.05 * i;
      text += fmt::format("{},{},{}", t, std::sin(t), 2 * std::cos(t));
      if (columns >= 2) text += fmt::format(",{},{}", std::cos(t), -2 * std::sin(t));
      if (columns == 3) text += fmt::format(",{},{}", -std::sin(t), -2 * std::cos(t));
      text += "\n";
    }
    const auto traj = kernels::csv_trajectory(write_file("good.csv", text), 2);
    for (double t = 0.5; t < 2.5; t += 0.0173) {
      double q[2], qd[2], qdd[2];
      traj->at(t, q, qd, qdd);
      CHECK(q[0] == Approx(std::sin(t)).epsilon(0).margin(columns == 3 ? 1e-9 : 2e-6));
      CHECK(q[1] == Approx(2 * std::cos(t)).epsilon(0).margin(columns == 3 ? 2e-9 : 4e-6));
      CHECK(qd[0] == Approx(std::cos(t)).epsilon(0).margin(columns == 3 ? 1e-7 : 1e-4));
      CHECK(qdd[0] == Approx(-std::sin(t)).epsilon(0).margin(columns == 3 ? 1e-5 : 1e-2));
    }
    double q[2], qd[2], qdd[2];
    traj->at(10, q, qd, qdd);  // after the last knot: held, at rest
    CHECK(q[0] == Approx(std::sin(3.0)));
    CHECK(qd[0] == 0);
  }
}

TEST_CASE("a bad CSV trajectory is refused at its file, line and column", "[plant][trajectory][csv]") {
  struct Bad {
    const char* text;
    int line, column;
    const char* message;
  };
  for (const Bad& b : {Bad{"t,q1,q2\n0,0,0\n0.1,0.2,x\n", 3, 9, "'x' is not a finite number"},
                       Bad{"0,0,0\n0.1,0.2\n", 2, 1, "2 fields where the first row has 3"},
                       Bad{"0,0,0,1\n", 1, 1, "4 fields: a 2-joint trajectory takes"},
                       Bad{"# knots\n0,0,0\n0.2,1,1\n0.2,1,1\n", 4, 1, "time 0.2 is not after the previous row's 0.2"},
                       Bad{"t,q1,q2\n", 0, 0, "the trajectory file has no rows"},
                       Bad{"0,0,inf\n", 1, 5, "'inf' is not a finite number"}}) {
    CAPTURE(b.text);
    const std::string path = write_file("bad.csv", b.text);
    try {
      (void)kernels::csv_trajectory(path, 2);
      FAIL("accepted");
    } catch (const net::TopologyError& e) {
      CHECK(e.where().file == path);
      CHECK(e.where().line == b.line);
      CHECK(e.where().column == b.column);
      CHECK_THAT(e.message(), Catch::Matchers::Contains(b.message));
    }
  }
}
