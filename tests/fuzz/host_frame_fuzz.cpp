// libFuzzer harness for the host link's frame decoder (docs/host-protocol.md). Any bytes, cut
// into any pieces, must decode to frames or throw ProtocolError; every frame decoded must
// survive encode and decode unchanged. Half the inputs are a valid conversation with the fuzzer's
// bytes written over it, so the decoder's deeper checks are reached without a seed corpus.
//   cmake --preset fuzz && cmake --build build/fuzz --target host_frame_fuzz
#include <cstddef>
#include <cstdint>
#include <vector>

#include "emulator/host/frame.hpp"

using namespace t800emu::host;

namespace {

std::vector<std::uint8_t> conversation() {
  std::vector<std::uint8_t> out;
  auto add = [&](const Frame& f) {
    const auto b = encode(f);
    out.insert(out.end(), b.begin(), b.end());
  };
  add(Hello{kProtocolVersion, Role::plant, 4, 1'000'000, 2, 8, 2, "paper"});
  for (std::uint64_t k = 0; k < 3; ++k) add(Request{k, static_cast<std::int64_t>(k) * 1'000'000'000});
  for (std::uint64_t k = 0; k < 3; ++k) add(Sample{k, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8}});
  add(Outputs{0, 140'450'000, {1.0, -2.0}});
  add(Error{ErrorCode::timeout, "slow"});
  add(Metric{"rms.q1", "RMS error, joint 1", "rad", 6, 0.01});
  add(Bye{3});
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  std::vector<std::uint8_t> bytes;
  const bool overlay = data[0] & 1;
  const std::size_t piece = 1 + data[1] % 64;  // TCP's reads: any size
  data += 2;
  size -= 2;
  if (overlay) {
    bytes = conversation();
    for (std::size_t i = 0; i + 1 < size; i += 2) bytes[(data[i] * 7u + i) % bytes.size()] ^= data[i + 1];
  } else {
    bytes.assign(data, data + size);
  }
  FrameDecoder d;
  try {
    for (std::size_t at = 0; at < bytes.size(); at += piece) {
      const std::size_t n = at + piece <= bytes.size() ? piece : bytes.size() - at;
      d.feed({bytes.data() + at, n});
      while (auto f = d.next()) {
        FrameDecoder again;
        again.feed(encode(*f));
        const auto back = again.next();
        if (!back || !(*back == *f) || again.pending() != 0) __builtin_trap();
      }
      if (d.pending() > bytes.size()) __builtin_trap();
    }
  } catch (const ProtocolError&) {
    // refused: the server answers with an error frame and closes the connection
  }
  return 0;
}
