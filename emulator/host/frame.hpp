#pragma once
// The host link's wire protocol (docs/host-protocol.md), version 1: what crosses the TCP
// connection between `t800emu serve` (the emulated network's link adapter) and a plant. Every
// frame is a little-endian u32 length, then that many bytes: a u8 type and the type's body. The
// decoder is incremental (bytes arrive as TCP gives them) and bounded: a frame longer than
// kMaxFrameBytes is refused from its length alone, before its body is read.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace t800emu::host {

inline constexpr std::uint16_t kProtocolVersion = 1;
inline constexpr std::uint32_t kMaxFrameBytes = 1024;     // after the length field
inline constexpr std::size_t kMaxValues = 64;             // per message: kernels::kMaxMessageValues
inline constexpr std::size_t kMaxNameBytes = 32;          // robot name in the hello
inline constexpr std::size_t kMaxErrorTextBytes = 512;

enum class FrameType : std::uint8_t { hello = 1, request = 2, sample = 3, outputs = 4, error = 5, bye = 6, metric = 7 };

enum class Role : std::uint8_t { emulator = 0, plant = 1 };

// Who is talking and what the loop carries; each side sends one first and checks the other's.
struct Hello {
  std::uint16_t version = kProtocolVersion;
  Role role = Role::plant;
  std::uint8_t precision_bytes = 4;  // REAL32 or REAL64 on the transputer
  std::uint32_t period_ns = 0;
  std::uint16_t joints = 0;
  std::uint16_t sample_values = 0;
  std::uint16_t output_values = 0;
  std::string robot;
  bool operator==(const Hello&) const = default;
};

// The emulator asks for period k's sensors, read at emulated instant `emulated_ps` (ps from the
// run's start): the plant integrates up to that instant, holding each torque from the instant
// its Outputs frame says, and answers with a Sample.
struct Request {
  std::uint64_t period = 0;
  std::int64_t emulated_ps = 0;
  bool operator==(const Request&) const = default;
};

// The sensors of period k (plant to emulator), the answer to its Request.
struct Sample {
  std::uint64_t period = 0;
  std::vector<double> values;
  bool operator==(const Sample&) const = default;
};

// The controller's outputs for period k (emulator to plant), with the emulated instant, in ps
// from the run's start, at which they left the network.
struct Outputs {
  std::uint64_t period = 0;
  std::int64_t emulated_ps = 0;
  std::vector<double> values;
  bool operator==(const Outputs&) const = default;
};

enum class ErrorCode : std::uint16_t {
  malformed = 1,      // a body that does not parse, or a value that is not finite
  oversized = 2,      // a length above kMaxFrameBytes (or zero)
  unknown_type = 3,
  version = 4,        // the peer speaks another protocol version
  out_of_order = 5,   // a frame the conversation did not expect now
  mismatch = 6,       // the hello's shape is not this run's
  timeout = 7,
  stopping = 8,       // the server is shutting down
  failed = 9,         // the emulated program failed (deadlock, divergence): the last code
};
std::string_view name_of(ErrorCode);

struct Error {
  ErrorCode code = ErrorCode::malformed;
  std::string text;
  bool operator==(const Error&) const = default;
};

// The end of a conversation: the periods the sender completed.
struct Bye {
  std::uint64_t periods = 0;
  bool operator==(const Bye&) const = default;
};

// One figure of merit the plant measured over the run (tracking error, torque, ...), sent after
// the emulator's bye and before the plant's, so the emulator's report holds what the robot saw
// (program::Metric's fields).
struct Metric {
  std::string key, label, unit;
  std::uint8_t decimals = 6;
  double value = 0;
  bool operator==(const Metric&) const = default;
};
inline constexpr std::size_t kMaxMetricTextBytes = 96;  // each of key, label and unit

using Frame = std::variant<Hello, Request, Sample, Outputs, Error, Bye, Metric>;

// A frame the peer sent that breaks the protocol: answered with an Error frame of this code,
// then the connection is closed.
class ProtocolError : public std::runtime_error {
 public:
  ProtocolError(ErrorCode code, const std::string& what) : std::runtime_error(what), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

// The frame's bytes, length field included. Throws std::invalid_argument for a frame the protocol
// cannot carry (too many values, a name too long): the sender's own bug.
std::vector<std::uint8_t> encode(const Frame& frame);

class FrameDecoder {
 public:
  void feed(std::span<const std::uint8_t> bytes);
  // The next whole frame, if its bytes have all arrived; throws ProtocolError for a bad one
  // (after which the decoder is of no further use: the connection is to be closed).
  std::optional<Frame> next();
  // Bytes received but not yet part of a returned frame (a frame cut short by a disconnect).
  std::size_t pending() const { return buffer_.size() - read_; }

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t read_ = 0;
};

}  // namespace t800emu::host
