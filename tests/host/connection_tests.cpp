// The host link's TCP connection on loopback: frames both ways, time-outs, a peer that closes
// mid-frame, a bad frame answered with its error frame and the listener still serving. Every
// socket a test opens, it closes; nothing listens beyond 127.0.0.1.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstring>
#include <thread>

#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it

#include <boost/asio.hpp>

#include "emulator/host/connection.hpp"

using namespace t800emu::host;
using namespace std::chrono_literals;
namespace asio = boost::asio;

namespace {

// Raw bytes to the listener, as a broken or hostile peer would send them.
struct RawPeer {
  asio::io_context io;
  asio::ip::tcp::socket socket{io};
  explicit RawPeer(std::uint16_t port) { socket.connect({asio::ip::make_address("127.0.0.1"), port}); }
  void write(const std::vector<std::uint8_t>& b) { asio::write(socket, asio::buffer(b)); }
  std::vector<std::uint8_t> read_all() {
    std::vector<std::uint8_t> out;
    boost::system::error_code ec;
    std::array<std::uint8_t, 512> buf;
    for (;;) {
      const std::size_t n = socket.read_some(asio::buffer(buf), ec);
      out.insert(out.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
      if (ec) return out;
    }
  }
};

Error error_in(const std::vector<std::uint8_t>& bytes) {
  FrameDecoder d;
  d.feed(bytes);
  auto f = d.next();
  REQUIRE(f.has_value());
  REQUIRE(std::holds_alternative<Error>(*f));
  return std::get<Error>(*f);
}

}  // namespace

TEST_CASE("endpoints: a port alone is loopback, an address is taken as given, bad ones are refused") {
  CHECK(Endpoint::parse("5000").text() == "127.0.0.1:5000");
  CHECK(Endpoint::parse("0.0.0.0:80").address == "0.0.0.0");
  CHECK(Endpoint::parse("[::1]:7").text() == "[::1]:7");
  CHECK_THROWS_WITH(Endpoint::parse("127.0.0.1:70000"), Catch::Contains("0 to 65535"));
  CHECK_THROWS_WITH(Endpoint::parse("localhost:5000"), Catch::Contains("not an IP address"));
  CHECK_THROWS_WITH(Endpoint::parse(":5000"), Catch::Contains("no address"));
  CHECK_THROWS(Endpoint::parse("12x"));
}

TEST_CASE("frames cross loopback both ways, in order") {
  Listener listener(Endpoint::parse("127.0.0.1:0"));
  std::thread plant([port = listener.port()] {
    auto c = Connection::connect({"127.0.0.1", port}, 2s);
    c.send(Hello{kProtocolVersion, Role::plant, 4, 1'000'000, 2, 8, 2, "paper"}, 1s);
    for (std::uint64_t k = 0; k < 100; ++k) {
      const auto q = std::get<Request>(c.receive(2s));
      CHECK(q.period == k);
      c.send(Sample{k, {static_cast<double>(k)}}, 1s);
    }
    CHECK(std::get<Bye>(c.receive(2s)).periods == 100);
  });
  auto c = listener.accept(2s);
  REQUIRE(c.has_value());
  CHECK(std::get<Hello>(c->receive(2s)).robot == "paper");
  for (std::uint64_t k = 0; k < 100; ++k) {
    c->send(Request{k, static_cast<std::int64_t>(k) * 1'000'000'000}, 1s);
    CHECK(std::get<Sample>(c->receive(2s)).values == std::vector<double>{static_cast<double>(k)});
  }
  c->send(Bye{100}, 1s);
  plant.join();
}

TEST_CASE("waits are bounded: no peer, a silent peer") {
  Listener listener(Endpoint::parse("127.0.0.1:0"));
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_FALSE(listener.accept(50ms).has_value());
  RawPeer silent(listener.port());
  auto c = listener.accept(2s);
  REQUIRE(c.has_value());
  try {
    (void)c->receive(50ms);
    FAIL("a frame came from a silent peer");
  } catch (const ProtocolError& e) {
    CHECK(e.code() == ErrorCode::timeout);
  }
  CHECK(std::chrono::steady_clock::now() - t0 < 10s);  // a sanity bound, not a timing test
}

TEST_CASE("a peer that closes inside a frame is reported with the bytes that came") {
  Listener listener(Endpoint::parse("127.0.0.1:0"));
  {
    RawPeer peer(listener.port());
    auto c = listener.accept(2s);
    REQUIRE(c.has_value());
    auto frame = encode(Sample{0, {1.0, 2.0}});
    frame.resize(10);
    peer.write(frame);
    peer.socket.close();
    CHECK_THROWS_WITH(c->receive(2s), Catch::Contains("inside a frame (10 bytes"));
  }
}

TEST_CASE("a bad frame is answered with its error frame and closed, the listener serves the next peer") {
  Listener listener(Endpoint::parse("127.0.0.1:0"));
  for (int round = 0; round < 3; ++round) {
    RawPeer peer(listener.port());
    auto c = listener.accept(2s);
    REQUIRE(c.has_value());
    peer.write({0xff, 0xff, 0xff, 0x7f});  // a length of 2 GiB
    try {
      (void)c->receive(2s);
      FAIL("an oversized frame was accepted");
    } catch (const ProtocolError& e) {
      c->refuse(e);
    }
    CHECK_FALSE(c->is_open());
    const Error e = error_in(peer.read_all());  // the error, then the close
    CHECK(e.code == ErrorCode::oversized);
    CHECK_THAT(e.text, Catch::Contains("frame length"));
  }
}

TEST_CASE("connecting where nothing listens fails with a message") {
  std::uint16_t port;
  {
    Listener l(Endpoint::parse("127.0.0.1:0"));
    port = l.port();
  }
  CHECK_THROWS_WITH(Connection::connect({"127.0.0.1", port}, 1s), Catch::Contains("cannot connect to 127.0.0.1:"));
}
