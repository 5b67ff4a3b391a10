// The conversation across the host link on loopback: the emulator's side (RemotePlant) in the
// test's thread, the robot's (run_plant) in another, as serve and plant --connect will run
// them. The robot is a 1-DOF integrator x' = u, so every sample is worked out by hand.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include "emulator/host/connection.hpp"
#include "emulator/host/plant_client.hpp"
#include "emulator/host/remote_plant.hpp"

using namespace t800emu::host;
using namespace std::chrono_literals;

namespace {

constexpr std::int64_t kMs = 1'000'000'000;  // ps

Hello run_hello() { return Hello{kProtocolVersion, Role::emulator, 4, 1'000'000, 1, 1, 1, "integrator"}; }

// x' = u, integrated exactly between the instants it is told about.
struct Integrator final : RobotSide {
  Hello me = [] {
    Hello h = run_hello();
    h.role = Role::plant;
    return h;
  }();
  double x = 0, u = 0;
  std::int64_t t = 0;
  Hello hello() const override { return me; }
  void advance_to(std::int64_t to) override {
    x += u * static_cast<double>(to - t) / static_cast<double>(kMs);
    t = to;
  }
  void sample(std::span<double> v) override { v[0] = x; }
  void apply(std::span<const double> out) override { u = out[0]; }
  std::vector<Metric> metrics() const override { return {Metric{"x.final", "x at the end", "m", 3, x}}; }
};

// The robot's side in a thread, its outcome kept for the test to check after join.
struct PlantThread {
  std::thread thread;
  PlantRun run;
  std::string failure;
  template <class Robot>
  PlantThread(std::uint16_t port, Robot& robot) {
    thread = std::thread([this, port, &robot] {
      try {
        auto c = Connection::connect({"127.0.0.1", port}, 2s);
        run = run_plant(c, robot, 2s);
      } catch (const std::exception& e) {
        failure = e.what();
      }
    });
  }
  ~PlantThread() {
    if (thread.joinable()) thread.join();
  }
};

RemotePlant accept_plant(Listener& l, Pacing pacing = Pacing::lockstep, Timeouts t = {}) {
  auto c = l.accept(2s);
  REQUIRE(c.has_value());
  return RemotePlant(std::move(*c), run_hello(), pacing, t);
}

}  // namespace

TEST_CASE("a run across loopback: each torque holds from the instant it left the network") {
  Listener listener(Endpoint::parse("127.0.0.1:0"));
  Integrator robot;
  PlantThread plant(listener.port(), robot);
  RemotePlant remote = accept_plant(listener);
  // Period k samples at k ms; its output u_k = k + 1 leaves 0.3 ms later. By hand, in ms:
  // x(k) = sum_{j<k-1} (j+1) * 1 + k * 0.7 = (k-1)k/2 + 0.7k for k >= 1.
  for (std::uint64_t k = 0; k < 10; ++k) {
    const auto s = remote.sample(k, static_cast<std::int64_t>(k) * kMs);
    const double kk = static_cast<double>(k);
    CHECK(s.at(0) == Approx((kk - 1) * kk / 2 + 0.7 * kk).margin(1e-12));
    const double u = kk + 1;
    remote.outputs(k, static_cast<std::int64_t>(k) * kMs + 3 * kMs / 10, std::span<const double>(&u, 1));
  }
  const auto metrics = remote.finish(10);
  REQUIRE(metrics.size() == 1);
  CHECK(metrics[0].key == "x.final");
  // x when the last outputs arrived, at 9.3 ms: x(9) + 0.3 u_8 = 36 + 6.3 + 0.3 x 9 = 45.
  CHECK(metrics[0].value == Approx(45.0).margin(1e-12));
  plant.thread.join();
  CHECK(plant.failure.empty());
  CHECK(plant.run.completed);
  CHECK(plant.run.periods == 10);
  CHECK(plant.run.outputs == 10);
  CHECK(remote.pacer().requests() == 10);
}

TEST_CASE("latency beyond the period: the next request goes out before the late torque, and the robot holds the old one") {
  Listener listener(Endpoint::parse("127.0.0.1:0"));
  Integrator robot;
  PlantThread plant(listener.port(), robot);
  RemotePlant remote = accept_plant(listener);
  const double one = 1;
  CHECK(remote.sample(0, 0).at(0) == 0);
  CHECK(remote.sample(1, kMs).at(0) == 0);                     // period 0's torque not out yet
  remote.outputs(0, 15 * kMs / 10, std::span<const double>(&one, 1));  // 1.5 ms
  CHECK(remote.sample(2, 2 * kMs).at(0) == Approx(0.5));       // held from 1.5 ms
  remote.finish(3);
  plant.thread.join();
  CHECK(plant.failure.empty());
}

TEST_CASE("a plant for another robot is refused at the hello, with the reason on both sides") {
  Listener listener(Endpoint::parse("127.0.0.1:0"));
  Integrator robot;
  robot.me.robot = "paper";
  PlantThread plant(listener.port(), robot);
  auto c = listener.accept(2s);
  REQUIRE(c.has_value());
  try {
    RemotePlant remote(std::move(*c), run_hello(), Pacing::lockstep);
    FAIL("the hello was accepted");
  } catch (const ProtocolError& e) {
    CHECK(e.code() == ErrorCode::mismatch);
    CHECK_THAT(e.what(), Catch::Contains("robot 'paper'"));
  }
  plant.thread.join();
  CHECK_THAT(plant.failure, Catch::Contains("mismatch") && Catch::Contains("robot 'paper'"));
}

// A robot that misbehaves on cue: answers for the wrong period, or goes silent.
struct Misbehaving final : RobotSide {
  Integrator base;
  enum class Fault { none, wrong_count, slow } fault = Fault::none;
  Hello hello() const override {
    Hello h = base.hello();
    if (fault == Fault::wrong_count) h.sample_values = 2;
    return h;
  }
  void advance_to(std::int64_t t) override {
    if (fault == Fault::slow) std::this_thread::sleep_for(300ms);
    base.advance_to(t);
  }
  void sample(std::span<double> v) override { base.sample(v); }
  void apply(std::span<const double> out) override { base.apply(out); }
};

TEST_CASE("a slow plant is timed out and told so") {
  Listener listener(Endpoint::parse("127.0.0.1:0"));
  Misbehaving robot;
  robot.fault = Misbehaving::Fault::slow;
  PlantThread plant(listener.port(), robot);
  Timeouts t;
  t.sample = 100ms;
  RemotePlant remote = accept_plant(listener, Pacing::lockstep, t);
  try {
    (void)remote.sample(0, 0);
    FAIL("a sample came from a plant that sleeps past the time-out");
  } catch (const ProtocolError& e) {
    CHECK(e.code() == ErrorCode::timeout);
  }
  plant.thread.join();
  CHECK_FALSE(plant.failure.empty());  // it found the connection closed under it
}

TEST_CASE("a plant that disconnects mid-run ends the run with what it said") {
  Listener listener(Endpoint::parse("127.0.0.1:0"));
  std::thread quitter([port = listener.port()] {
    auto c = Connection::connect({"127.0.0.1", port}, 2s);
    Integrator i;
    c.send(i.hello(), 1s);
    (void)c.receive(2s);  // the emulator's hello
    (void)c.receive(2s);  // the first request
    c.close();
  });
  RemotePlant remote = accept_plant(listener);
  CHECK_THROWS_AS(remote.sample(0, 0), PeerClosed);
  quitter.join();
}

TEST_CASE("realtime pacing holds each request to the host clock and reports the lag") {
  Listener listener(Endpoint::parse("127.0.0.1:0"));
  Integrator robot;
  PlantThread plant(listener.port(), robot);
  RemotePlant remote = accept_plant(listener, Pacing::realtime);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0; k < 20; ++k) (void)remote.sample(k, static_cast<std::int64_t>(k) * kMs);
  // 19 periods of waiting at the least: realtime never runs ahead of the host clock.
  CHECK(std::chrono::steady_clock::now() - t0 >= 19ms);
  remote.finish(20);
  plant.thread.join();
  CHECK(remote.pacer().requests() == 20);
  CHECK(remote.pacer().lag_us(0.5) <= remote.pacer().lag_us(0.99));
  CHECK(remote.pacer().lag_us(0.99) <= remote.pacer().worst_lag_us());
}

TEST_CASE("pacing names") {
  CHECK(pacing_from("lockstep") == Pacing::lockstep);
  CHECK(pacing_from("realtime") == Pacing::realtime);
  CHECK_THROWS_WITH(pacing_from("fast"), Catch::Contains("expected lockstep or realtime"));
}

TEST_CASE("a plant whose counts are not the controller's is refused at the hello") {
  Listener listener(Endpoint::parse("127.0.0.1:0"));
  Misbehaving robot;
  robot.fault = Misbehaving::Fault::wrong_count;
  PlantThread plant(listener.port(), robot);
  auto c = listener.accept(2s);
  REQUIRE(c.has_value());
  CHECK_THROWS_WITH(RemotePlant(std::move(*c), run_hello(), Pacing::lockstep), Catch::Contains("sends 2 sample values"));
  plant.thread.join();
  CHECK_THAT(plant.failure, Catch::Contains("mismatch"));
}

TEST_CASE("a sample for another period is refused as out of order, and the plant is told") {
  Listener listener(Endpoint::parse("127.0.0.1:0"));
  Error told;
  std::thread liar([port = listener.port(), &told] {
    auto c = Connection::connect({"127.0.0.1", port}, 2s);
    Integrator i;
    c.send(i.hello(), 1s);
    (void)c.receive(2s);  // the emulator's hello
    (void)c.receive(2s);  // period 0's request
    c.send(Sample{5, {0.0}}, 1s);
    told = std::get<Error>(c.receive(2s));
  });
  RemotePlant remote = accept_plant(listener);
  try {
    (void)remote.sample(0, 0);
    FAIL("period 5's sample was taken for period 0's");
  } catch (const ProtocolError& e) {
    CHECK(e.code() == ErrorCode::out_of_order);
  }
  liar.join();
  CHECK(told.code == ErrorCode::out_of_order);
  CHECK_THAT(told.text, Catch::Contains("period 5"));
}
