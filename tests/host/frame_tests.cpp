// The host link's frames (docs/host-protocol.md) byte by byte: each expected layout is written
// out field by field from the document's tables, not taken from the encoder.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "emulator/host/frame.hpp"

using namespace t800emu::host;
using Bytes = std::vector<std::uint8_t>;

namespace {

void le(Bytes& b, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void f64(Bytes& b, double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, 8);
  le(b, u, 8);
}
Bytes framed(const Bytes& body) {
  Bytes f;
  le(f, body.size(), 4);
  f.insert(f.end(), body.begin(), body.end());
  return f;
}

Frame decode_one(const Bytes& bytes) {
  FrameDecoder d;
  d.feed(bytes);
  auto f = d.next();
  REQUIRE(f.has_value());
  CHECK(d.pending() == 0);
  return *f;
}

ErrorCode refusal(const Bytes& bytes) {
  FrameDecoder d;
  d.feed(bytes);
  try {
    (void)d.next();
  } catch (const ProtocolError& e) {
    return e.code();
  }
  FAIL("the frame was accepted");
  return ErrorCode::malformed;
}

}  // namespace

TEST_CASE("a hello is type 1, version, role, precision, period, counts and the robot's name") {
  Bytes body{1};
  le(body, 1, 2);          // version
  body.push_back(1);       // plant
  body.push_back(4);       // REAL32
  le(body, 1'000'000, 4);  // 1 ms
  le(body, 2, 2);          // joints
  le(body, 8, 2);          // sample values
  le(body, 2, 2);          // output values
  body.push_back(5);
  for (char c : std::string("paper")) body.push_back(static_cast<std::uint8_t>(c));
  const Hello h{1, Role::plant, 4, 1'000'000, 2, 8, 2, "paper"};
  CHECK(encode(h) == framed(body));
  CHECK(body.size() == 1 + 2 + 1 + 1 + 4 + 2 + 2 + 2 + 1 + 5);
  CHECK(std::get<Hello>(decode_one(framed(body))) == h);
}

TEST_CASE("a request is type 2, the period and the emulated instant of its sampling") {
  Bytes q{2};
  le(q, 7, 8);
  le(q, 7'000'000'000ULL, 8);
  CHECK(encode(Request{7, 7'000'000'000LL}) == framed(q));
  CHECK(std::get<Request>(decode_one(framed(q))) == Request{7, 7'000'000'000LL});
}

TEST_CASE("a sample (type 3) is its period and counted REAL64 values, outputs (4) add the emulated instant") {
  Bytes s{3};
  le(s, 41, 8);
  le(s, 2, 2);
  f64(s, 0.25);
  f64(s, -1.5);
  CHECK(encode(Sample{41, {0.25, -1.5}}) == framed(s));
  CHECK(framed(s).size() == 4 + 1 + 8 + 2 + 16);
  CHECK(std::get<Sample>(decode_one(framed(s))) == Sample{41, {0.25, -1.5}});

  Bytes o{4};
  le(o, 41, 8);
  le(o, static_cast<std::uint64_t>(41'140'450'000LL), 8);
  le(o, 1, 2);
  f64(o, 3.0);
  const Outputs out{41, 41'140'450'000LL, {3.0}};
  CHECK(encode(out) == framed(o));
  CHECK(std::get<Outputs>(decode_one(framed(o))) == out);
}

TEST_CASE("an error frame carries its code and text, a long text is cut, never refused") {
  Bytes e{5};
  le(e, 6, 2);
  le(e, 2, 2);
  e.push_back('n');
  e.push_back('o');
  CHECK(encode(Error{ErrorCode::mismatch, "no"}) == framed(e));
  const auto cut = encode(Error{ErrorCode::failed, std::string(2000, 'x')});
  CHECK(cut.size() == 4 + 1 + 2 + 2 + kMaxErrorTextBytes);
  CHECK(std::get<Error>(decode_one(cut)).text.size() == kMaxErrorTextBytes);
  Bytes b{6};
  le(b, 1000, 8);
  CHECK(encode(Bye{1000}) == framed(b));
}

TEST_CASE("a metric (type 7) is its key, label and unit as counted text, decimals and the value") {
  Bytes m{7};
  for (std::string t : {"rms", "RMS error", "rad"}) {
    m.push_back(static_cast<std::uint8_t>(t.size()));
    for (char c : t) m.push_back(static_cast<std::uint8_t>(c));
  }
  m.push_back(6);
  f64(m, 0.125);
  const Metric metric{"rms", "RMS error", "rad", 6, 0.125};
  CHECK(encode(metric) == framed(m));
  CHECK(std::get<Metric>(decode_one(framed(m))) == metric);
  CHECK_THROWS_AS(encode(Metric{"", "x", "", 6, 1.0}), std::invalid_argument);
  CHECK_THROWS_AS(encode(Metric{"k", std::string(kMaxMetricTextBytes + 1, 'x'), "", 6, 1.0}), std::invalid_argument);
  auto bad = framed(m);
  bad[4 + 1 + 1] = 'R';  // a key outside a-z 0-9 - . _
  CHECK(refusal(bad) == ErrorCode::malformed);
}

TEST_CASE("frames arrive in pieces: the decoder waits for the whole frame, then returns them in order") {
  Bytes stream;
  for (std::uint64_t k = 0; k < 3; ++k) {
    const auto f = encode(Sample{k, {static_cast<double>(k)}});
    stream.insert(stream.end(), f.begin(), f.end());
  }
  FrameDecoder d;
  std::vector<std::uint64_t> got;
  for (std::uint8_t byte : stream) {
    d.feed({&byte, 1});
    while (auto f = d.next()) got.push_back(std::get<Sample>(*f).period);
  }
  CHECK(got == std::vector<std::uint64_t>{0, 1, 2});
  CHECK(d.pending() == 0);
  d.feed(Bytes{9, 0});  // half a length: a frame cut short by a disconnect
  CHECK_FALSE(d.next().has_value());
  CHECK(d.pending() == 2);
}

TEST_CASE("bad frames are refused with the code the peer is answered with") {
  SECTION("a length of zero, or above the bound, before any body arrives") {
    CHECK(refusal(Bytes{0, 0, 0, 0}) == ErrorCode::oversized);
    Bytes big;
    le(big, kMaxFrameBytes + 1, 4);
    CHECK(refusal(big) == ErrorCode::oversized);
  }
  SECTION("an unknown type") { CHECK(refusal(framed(Bytes{8})) == ErrorCode::unknown_type); }
  SECTION("a body that ends inside a field, or has bytes after its last") {
    Bytes s{3};
    le(s, 1, 8);
    le(s, 2, 2);
    f64(s, 1.0);  // one of the two values
    CHECK(refusal(framed(s)) == ErrorCode::malformed);
    f64(s, 2.0);
    s.push_back(0);
    CHECK(refusal(framed(s)) == ErrorCode::malformed);
  }
  SECTION("more values than a message holds, or a value that is not finite") {
    Bytes s{3};
    le(s, 0, 8);
    le(s, kMaxValues + 1, 2);
    CHECK(refusal(framed(s)) == ErrorCode::malformed);
    Bytes n{3};
    le(n, 0, 8);
    le(n, 1, 2);
    f64(n, std::numeric_limits<double>::quiet_NaN());
    CHECK(refusal(framed(n)) == ErrorCode::malformed);
  }
  SECTION("a hello with a precision, role or name the protocol does not have") {
    Hello h{1, Role::plant, 4, 1'000'000, 2, 8, 2, "paper"};
    auto f = encode(h);
    f[4 + 1 + 2 + 1] = 2;  // precision
    CHECK(refusal(f) == ErrorCode::malformed);
    f = encode(h);
    f[4 + 1 + 2] = 7;  // role
    CHECK(refusal(f) == ErrorCode::malformed);
    f = encode(h);
    f.back() = 'A';
    CHECK(refusal(f) == ErrorCode::malformed);
  }
  SECTION("an error frame with an unknown code") {
    Bytes e{5};
    le(e, 99, 2);
    le(e, 0, 2);
    CHECK(refusal(framed(e)) == ErrorCode::malformed);
  }
}

TEST_CASE("the encoder refuses what the protocol cannot carry") {
  CHECK_THROWS_AS(encode(Sample{0, std::vector<double>(kMaxValues + 1, 0.0)}), std::invalid_argument);
  CHECK_THROWS_AS(encode(Hello{1, Role::plant, 4, 1, 2, 8, 2, std::string(kMaxNameBytes + 1, 'a')}), std::invalid_argument);
}

TEST_CASE("a long conversation's buffer stays bounded") {
  FrameDecoder d;
  const auto f = encode(Sample{0, std::vector<double>(kMaxValues, 1.0)});
  for (int i = 0; i < 10'000; ++i) {
    d.feed(f);
    REQUIRE(d.next().has_value());
  }
  CHECK(d.pending() == 0);
}
