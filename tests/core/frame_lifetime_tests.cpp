// Coroutine frames die before what they point to (task.hpp, "Coroutine rules"): a Network
// destroys the frames of its blocked processes before its links, processors and processes go,
// so an object in a frame may still use them in its destructor.
#include <catch2/catch.hpp>

#include <coroutine>
#include <string>
#include <utility>

#include "emulator/net/network.hpp"
#include "emulator/net/topology.hpp"
#include "tests/support/two_linked_nodes.hpp"
#include "tests/core/helpers.hpp"

using namespace core_tests;
using t800emu::link::Side;
using t800emu::net::ConnectSpec;
using t800emu::net::Network;
using t800emu::net::NodeSpec;
using t800emu::net::Topology;
using t800emu::occam::Channel;
using t800emu::sim::Kernel;
using t800emu::sim::Task;
using t800emu::t800::Processor;

namespace {

// Nodes a and b (20 MHz) joined by one link at 20 Mbit/s.
Topology two_linked_nodes() { return t800emu::test::two_linked_nodes("test.top", 1); }

// Lives in a process's frame and, when the frame is destroyed, writes down what its process
// waits for, whether its processor still lists it and the bytes on its link: it reads the
// process, the processor and the link, which the Network owns.
struct Lookout {
  const Process& process;
  const Processor& cpu;
  const t800emu::link::Link& link;
  std::string& seen;
  Lookout(const Process& p, const Processor& c, const t800emu::link::Link& l, std::string& s)
      : process(p), cpu(c), link(l), seen(s) {}
  Lookout(const Lookout&) = delete;
  Lookout& operator=(const Lookout&) = delete;
  ~Lookout() {
    bool listed = false;
    for (const Process* q : cpu.processes()) listed = listed || q == &process;
    seen = process.name() + " waits for " + process.wait_state().object + (listed ? ", listed by " : ", not on ") +
           cpu.name() + ", " + std::to_string(link.bytes(Side::a) + link.bytes(Side::b)) + " bytes on the link";
  }
};

// Sets its flag when the frame holding it is destroyed (passed by value, it lives in the frame).
struct Marker {
  bool* destroyed;
  explicit Marker(bool& d) : destroyed(&d) {}
  Marker(Marker&& o) noexcept : destroyed(std::exchange(o.destroyed, nullptr)) {}
  Marker(const Marker&) = delete;
  Marker& operator=(const Marker&) = delete;
  Marker& operator=(Marker&&) = delete;
  ~Marker() {
    if (destroyed != nullptr) *destroyed = true;
  }
};

Task wait_forever(Marker marker) {
  co_await std::suspend_always{};
  (void)marker;
}

Task sleep_then_note(Kernel& k, Duration d, Marker marker, bool& woke) {
  co_await k.delay(d);
  woke = true;
  (void)marker;
}

// in ? x; out ! x, with a Lookout in the frame.
Task watched_relay(Process& p, const Processor& cpu, const t800emu::link::Link& link, Channel<int>& in,
                   Channel<int>& out, std::string& seen) {
  const Lookout lookout{p, cpu, link, seen};
  int x = 0;
  co_await in.in(p, x);
  co_await out.out(p, x);
}

}  // namespace

TEST_CASE("a deadlocked process's frame is destroyed while its network's processors and links are still there",
          "[kernel][memory][deadlock]") {
  // The channels are declared first, so they outlive the network and its frames.
  Channel<int> ab{"ab"}, ba{"ba"};
  std::string seen_by_p1, seen_by_p2;
  {
    Network net(two_linked_nodes());
    REQUIRE(net.join(ab, "a", "b"));
    REQUIRE(net.join(ba, "b", "a"));
    auto& a = *net.processor("a");
    auto& b = *net.processor("b");
    const auto& link = *net.connections().front().link;
    // p1 on a: ba ? x; ab ! x     p2 on b: ab ? x; ba ! x: both wait for ever.
    Process& p1 = a.create("p1", Priority::high);
    a.start(p1, watched_relay(p1, a, link, ba, ab, seen_by_p1));
    Process& p2 = b.create("p2", Priority::low);
    b.start(p2, watched_relay(p2, b, link, ab, ba, seen_by_p2));
    REQUIRE(net.kernel().run() == Kernel::Outcome::idle);
    CHECK(seen_by_p1.empty());  // blocked frames live until the network goes
  }
  CHECK(seen_by_p1 == "p1 waits for ba over link a.link0 <-> b.link1 (b->a), listed by a, 0 bytes on the link");
  CHECK(seen_by_p2 == "p2 waits for ab over link a.link0 <-> b.link1 (a->b), listed by b, 0 bytes on the link");
}

TEST_CASE("destroy_unfinished destroys every blocked frame at once, and calling it again does nothing",
          "[kernel][memory]") {
  Kernel k;
  bool first = false, second = false;
  k.spawn(wait_forever(Marker{first}), "first");
  k.spawn(wait_forever(Marker{second}), "second");
  REQUIRE(k.run() == Kernel::Outcome::idle);
  REQUIRE(k.live_frames() == 2);
  k.destroy_unfinished();
  CHECK(first);
  CHECK(second);
  CHECK(k.unfinished() == 0);
  CHECK(k.live_frames() == 0);
  k.destroy_unfinished();
  CHECK(k.run() == Kernel::Outcome::finished);
}

TEST_CASE("destroy_unfinished drops the pending events, which would resume the destroyed frames", "[kernel][memory]") {
  Kernel k;
  bool destroyed = false, woke = false;
  k.spawn(sleep_then_note(k, Duration::us(10), Marker{destroyed}, woke), "sleeper");
  REQUIRE(k.run(at_us(1)) == Kernel::Outcome::time_limit);
  k.destroy_unfinished();
  CHECK(destroyed);
  // Its wake-up at 10 us is gone: nothing is left to run.
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK_FALSE(woke);
  CHECK(k.now() == at_us(1));
}
