#pragma once
// The plant as the emulator sees it across the host link (the serving side of the
// conversation, docs/host-protocol.md): a hello each way, then per period a request answered by
// a sample, and the outputs pushed as they leave the network. Every frame the plant sends is
// checked: its period, its count of values; a fault is answered with an error frame, the
// connection closed, and the fault thrown to the caller (the run stops with its report).
#include <chrono>
#include <cstdint>
#include <span>
#include <vector>

#include "emulator/host/connection.hpp"
#include "emulator/host/frame.hpp"
#include "emulator/host/pacing.hpp"

namespace t800emu::host {

struct Timeouts {
  std::chrono::milliseconds hello{5000};   // for the plant's hello after it connects
  std::chrono::milliseconds sample{2000};  // for each sample after its request
  std::chrono::milliseconds send{2000};    // for the plant to take a frame
};

class RemotePlant {
 public:
  // Sends `run` as the emulator's hello and checks the plant's against it; throws ProtocolError
  // (after refusing the peer) or PeerClosed.
  RemotePlant(Connection connection, const Hello& run, Pacing pacing, Timeouts timeouts = {});

  // Period k's sensors, read at emulated instant t (ps from the run's start). In realtime
  // pacing the request waits for the host's clock to reach t first.
  std::vector<double> sample(std::uint64_t k, std::int64_t t_ps);
  // Period k's outputs, left the network at emulated instant t.
  void outputs(std::uint64_t k, std::int64_t t_ps, std::span<const double> values);
  // The run's end: bye, then the plant's metrics and its bye (at most kMaxMetrics); or its
  // failure (an error frame).
  static constexpr std::size_t kMaxMetrics = 256;
  std::vector<Metric> finish(std::uint64_t periods);
  void fail(ErrorCode code, const std::string& why);

  const Pacer& pacer() const { return pacer_; }
  std::string peer() const { return connection_.peer(); }

 private:
  Frame expect_any(std::chrono::milliseconds timeout);  // an error frame from the plant is thrown
  template <class F>
  F expect(std::chrono::milliseconds timeout, const char* what);
  [[noreturn]] void refuse(ErrorCode code, const std::string& why);

  Connection connection_;
  Hello run_;
  Pacer pacer_;
  Timeouts timeouts_;
};

}  // namespace t800emu::host
