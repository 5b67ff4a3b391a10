// A hostile client for `t800emu serve` (issue 14's fuzz test; run by serve_fuzz.sh): it opens
// connection after connection and sends random and mutated frames — before the hello, as the
// hello, and in the middle of a run after some valid samples — and checks that the server
// answers each bad frame with an error frame or closes the connection, within a bound, never
// leaving it hanging. Usage: serve_fuzz PORT BAD_FRAMES SEED ROBOT SAMPLE_VALUES OUTPUT_VALUES PERIOD_NS
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it
#include <vector>

#include <boost/asio.hpp>

#include "emulator/host/frame.hpp"

namespace asio = boost::asio;
using asio::ip::tcp;
using namespace t800emu::host;
using Bytes = std::vector<std::uint8_t>;

namespace {

struct Run {
  std::mt19937_64 rng;
  Hello hello;
  std::uint64_t bad = 0, valid = 0, connections = 0, answered = 0, closed = 0;
};

std::uint64_t pick(Run& r, std::uint64_t n) { return std::uniform_int_distribution<std::uint64_t>(0, n - 1)(r.rng); }

Bytes random_bytes(Run& r, std::size_t n) {
  Bytes b(n);
  for (auto& x : b) x = static_cast<std::uint8_t>(pick(r, 256));
  return b;
}

// A valid frame with a few of its bytes changed, cut short, or grown; or noise; or a frame of
// the right shape with values the run cannot take.
Bytes bad_frame(Run& r, const Bytes& valid) {
  Bytes f = valid;
  switch (pick(r, 6)) {
    case 0: return random_bytes(r, 1 + pick(r, 64));
    case 1:  // flip bytes
      for (int i = 0, n = 1 + static_cast<int>(pick(r, 4)); i < n; ++i) f[pick(r, f.size())] ^= static_cast<std::uint8_t>(1 + pick(r, 255));
      return f;
    case 2: f.resize(1 + pick(r, f.size() - 1)); return f;  // truncated
    case 3: {  // an oversized length
      const std::uint32_t n = kMaxFrameBytes + 1 + static_cast<std::uint32_t>(pick(r, 1u << 20));
      for (int i = 0; i < 4; ++i) f[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(n >> (8 * i));
      return f;
    }
    case 4: return encode(Sample{pick(r, 1000) + 1000, std::vector<double>(r.hello.sample_values, 0.5)});  // out of order
    default: return encode(Outputs{0, 0, {1.0}});  // the emulator's own frame, from the plant
  }
}

// Reads what the server says until it closes (true) or the bound passes (false: it hangs).
bool until_closed(tcp::socket& s, asio::io_context& io, Run& r) {
  FrameDecoder d;
  std::array<std::uint8_t, 4096> buf{};
  bool done = false, closed = false;
  std::function<void()> read = [&] {
    s.async_read_some(asio::buffer(buf), [&](const boost::system::error_code& ec, std::size_t n) {
      if (n > 0) d.feed({buf.data(), n});
      if (ec) {
        closed = true;
        done = true;
        return;
      }
      read();
    });
  };
  read();
  io.restart();
  io.run_for(std::chrono::seconds(10));
  if (!done) return false;
  bool error = false;
  try {
    while (auto f = d.next()) error = error || std::holds_alternative<Error>(*f);
  } catch (const ProtocolError&) {
    return false;  // the server itself sent a bad frame
  }
  if (error) ++r.answered;
  if (closed) ++r.closed;
  return true;
}

Frame read_frame(tcp::socket& s, FrameDecoder& d) {
  std::array<std::uint8_t, 4096> buf{};
  for (;;) {
    if (auto f = d.next()) return *f;
    const std::size_t n = s.read_some(asio::buffer(buf));
    d.feed({buf.data(), n});
  }
}

bool one_connection(Run& r, std::uint16_t port) {
  asio::io_context io;
  tcp::socket s(io);
  s.connect({asio::ip::make_address("127.0.0.1"), port});
  ++r.connections;
  Hello mine = r.hello;
  mine.role = Role::plant;
  const std::uint64_t stage = pick(r, 100);
  if (stage < 45) {  // instead of the hello: noise or a mutated hello
    asio::write(s, asio::buffer(bad_frame(r, encode(mine))));
  } else if (stage < 90) {  // a hello, mutated in a field the run checks
    Hello h = mine;
    switch (pick(r, 5)) {
      case 0: h.version = static_cast<std::uint16_t>(2 + pick(r, 100)); break;
      case 1: h.robot = "puma560"; break;
      case 2: h.sample_values = static_cast<std::uint16_t>(h.sample_values + 1); break;
      case 3: h.period_ns += 1; break;
      default: h.precision_bytes = h.precision_bytes == 4 ? 8 : 4; break;
    }
    asio::write(s, asio::buffer(encode(h)));
  } else {  // a valid hello and some valid periods, then a bad frame in the run
    asio::write(s, asio::buffer(encode(mine)));
    FrameDecoder d;
    try {
      if (!std::holds_alternative<Hello>(read_frame(s, d))) return false;
      for (std::uint64_t k = 0, n = pick(r, 20); k < n; ++k) {
        const Frame f = read_frame(s, d);
        if (const auto* q = std::get_if<Request>(&f)) {
          asio::write(s, asio::buffer(encode(Sample{q->period, std::vector<double>(mine.sample_values, 0.1)})));
          ++r.valid;
        }
      }
    } catch (const std::exception&) {
      // the server closed first: it may, if a sample was too slow
    }
    asio::write(s, asio::buffer(bad_frame(r, encode(Sample{0, std::vector<double>(mine.sample_values, 0.1)}))));
  }
  ++r.bad;
  boost::system::error_code ignored;
  s.shutdown(tcp::socket::shutdown_send, ignored);  // a truncated frame then ends in EOF, not a time-out
  return until_closed(s, io, r);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 8) {
    std::fprintf(stderr, "usage: serve_fuzz PORT BAD_FRAMES SEED ROBOT SAMPLE_VALUES OUTPUT_VALUES PERIOD_NS\n");
    return 64;
  }
  const auto port = static_cast<std::uint16_t>(std::atoi(argv[1]));
  const std::uint64_t frames = std::strtoull(argv[2], nullptr, 10);
  Run r{std::mt19937_64(std::strtoull(argv[3], nullptr, 10)), {}};
  r.hello = Hello{kProtocolVersion, Role::plant, 4, static_cast<std::uint32_t>(std::strtoul(argv[7], nullptr, 10)), 0,
                  static_cast<std::uint16_t>(std::atoi(argv[5])), static_cast<std::uint16_t>(std::atoi(argv[6])), argv[4]};
  r.hello.joints = r.hello.output_values;
  while (r.bad < frames) {
    try {
      if (!one_connection(r, port)) {
        std::fprintf(stderr, "serve_fuzz: the server left connection %llu open past the bound\n", static_cast<unsigned long long>(r.connections));
        return 1;
      }
    } catch (const std::exception& e) {
      // a write into a connection the server already closed: a close is an answer
      ++r.closed;
    }
  }
  std::printf("serve_fuzz: %llu bad frames over %llu connections (%llu valid samples among them); %llu answered with an error frame, %llu closed\n",
              static_cast<unsigned long long>(r.bad), static_cast<unsigned long long>(r.connections), static_cast<unsigned long long>(r.valid),
              static_cast<unsigned long long>(r.answered), static_cast<unsigned long long>(r.closed));
  return r.closed + r.answered >= r.bad ? 0 : 1;
}
