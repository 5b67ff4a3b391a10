#include "emulator/host/frame.hpp"

#include <bit>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

namespace t800emu::host {

namespace {

static_assert(std::endian::native == std::endian::little, "the codec copies little-endian words as they are");

class Writer {
 public:
  template <class T>
  void put(T v) {
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out_.insert(out_.end(), b, b + sizeof(T));
  }
  void bytes(std::string_view s) { out_.insert(out_.end(), s.begin(), s.end()); }
  void values(const std::vector<double>& v) {
    if (v.size() > kMaxValues) throw std::invalid_argument(fmt::format("{} values in one frame (at most {})", v.size(), kMaxValues));
    put(static_cast<std::uint16_t>(v.size()));
    for (double x : v) put(x);
  }
  // The length field, written last over the four bytes kept for it.
  std::vector<std::uint8_t> framed() && {
    const auto n = static_cast<std::uint32_t>(out_.size() - 4);
    std::memcpy(out_.data(), &n, 4);
    return std::move(out_);
  }

 private:
  std::vector<std::uint8_t> out_ = std::vector<std::uint8_t>(4);
};

// Reads one frame's body; every read past its end, and every byte left over, is malformed.
class Reader {
 public:
  Reader(std::span<const std::uint8_t> body, std::string_view frame) : body_(body), frame_(frame) {}
  template <class T>
  T get(std::string_view field) {
    need(sizeof(T), field);
    T v;
    std::memcpy(&v, body_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string text(std::size_t n, std::size_t limit, std::string_view field) {
    if (n > limit) throw ProtocolError(ErrorCode::malformed, fmt::format("{} frame: {} of {} bytes (at most {})", frame_, field, n, limit));
    need(n, field);
    std::string s(reinterpret_cast<const char*>(body_.data() + at_), n);
    at_ += n;
    return s;
  }
  std::vector<double> values(std::string_view field) {
    const auto n = get<std::uint16_t>(field);
    if (n > kMaxValues) throw ProtocolError(ErrorCode::malformed, fmt::format("{} frame: {} {} (at most {})", frame_, n, field, kMaxValues));
    std::vector<double> v(n);
    for (auto& x : v) {
      x = get<double>(field);
      if (!std::isfinite(x)) throw ProtocolError(ErrorCode::malformed, fmt::format("{} frame: a value of {} is not finite", frame_, field));
    }
    return v;
  }
  void end() const {
    if (at_ != body_.size()) {
      throw ProtocolError(ErrorCode::malformed, fmt::format("{} frame: {} bytes after its last field", frame_, body_.size() - at_));
    }
  }

 private:
  void need(std::size_t n, std::string_view field) const {
    if (body_.size() - at_ < n) throw ProtocolError(ErrorCode::malformed, fmt::format("{} frame ends inside its {}", frame_, field));
  }
  std::span<const std::uint8_t> body_;
  std::string_view frame_;
  std::size_t at_ = 0;
};

// A robot name: the characters of a PARAM word (net/topology.cpp), so it can be checked against one.
bool is_name(std::string_view s) {
  for (char c : s) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '.' || c == '_')) return false;
  }
  return true;
}

Frame decode_body(std::span<const std::uint8_t> frame) {
  const auto type = frame[0];
  const auto body = frame.subspan(1);
  switch (static_cast<FrameType>(type)) {
    case FrameType::hello: {
      Reader r(body, "hello");
      Hello h;
      h.version = r.get<std::uint16_t>("version");
      const auto role = r.get<std::uint8_t>("role");
      if (role > 1) throw ProtocolError(ErrorCode::malformed, fmt::format("hello frame: role {} (0 emulator, 1 plant)", role));
      h.role = static_cast<Role>(role);
      h.precision_bytes = r.get<std::uint8_t>("precision");
      if (h.precision_bytes != 4 && h.precision_bytes != 8) {
        throw ProtocolError(ErrorCode::malformed, fmt::format("hello frame: precision of {} bytes (4 or 8)", h.precision_bytes));
      }
      h.period_ns = r.get<std::uint32_t>("period");
      h.joints = r.get<std::uint16_t>("joints");
      h.sample_values = r.get<std::uint16_t>("sample count");
      h.output_values = r.get<std::uint16_t>("output count");
      if (h.sample_values > kMaxValues || h.output_values > kMaxValues) {
        throw ProtocolError(ErrorCode::malformed, fmt::format("hello frame: more than {} values a message", kMaxValues));
      }
      h.robot = r.text(r.get<std::uint8_t>("robot name length"), kMaxNameBytes, "robot name");
      if (!is_name(h.robot)) throw ProtocolError(ErrorCode::malformed, "hello frame: the robot name has a character outside a-z 0-9 - . _");
      r.end();
      return h;
    }
    case FrameType::request: {
      Reader r(body, "request");
      Request q;
      q.period = r.get<std::uint64_t>("period");
      q.emulated_ps = r.get<std::int64_t>("emulated time");
      r.end();
      return q;
    }
    case FrameType::sample: {
      Reader r(body, "sample");
      Sample s;
      s.period = r.get<std::uint64_t>("period");
      s.values = r.values("values");
      r.end();
      return s;
    }
    case FrameType::outputs: {
      Reader r(body, "outputs");
      Outputs o;
      o.period = r.get<std::uint64_t>("period");
      o.emulated_ps = r.get<std::int64_t>("emulated time");
      o.values = r.values("values");
      r.end();
      return o;
    }
    case FrameType::error: {
      Reader r(body, "error");
      Error e;
      const auto code = r.get<std::uint16_t>("code");
      if (code < 1 || code > static_cast<std::uint16_t>(ErrorCode::failed)) throw ProtocolError(ErrorCode::malformed, fmt::format("error frame: unknown code {}", code));
      e.code = static_cast<ErrorCode>(code);
      e.text = r.text(r.get<std::uint16_t>("text length"), kMaxErrorTextBytes, "text");
      r.end();
      return e;
    }
    case FrameType::metric: {
      Reader r(body, "metric");
      Metric m;
      m.key = r.text(r.get<std::uint8_t>("key length"), kMaxMetricTextBytes, "key");
      if (m.key.empty() || !is_name(m.key)) throw ProtocolError(ErrorCode::malformed, "metric frame: the key is empty or has a character outside a-z 0-9 - . _");
      m.label = r.text(r.get<std::uint8_t>("label length"), kMaxMetricTextBytes, "label");
      m.unit = r.text(r.get<std::uint8_t>("unit length"), kMaxMetricTextBytes, "unit");
      m.decimals = r.get<std::uint8_t>("decimals");
      if (m.decimals > 12) throw ProtocolError(ErrorCode::malformed, fmt::format("metric frame: {} decimals (at most 12)", m.decimals));
      m.value = r.get<double>("value");
      if (!std::isfinite(m.value)) throw ProtocolError(ErrorCode::malformed, "metric frame: the value is not finite");
      r.end();
      return m;
    }
    case FrameType::bye: {
      Reader r(body, "bye");
      Bye b;
      b.periods = r.get<std::uint64_t>("periods");
      r.end();
      return b;
    }
  }
  throw ProtocolError(ErrorCode::unknown_type, fmt::format("frame of unknown type {}", type));
}

}  // namespace

std::string_view name_of(ErrorCode c) {
  switch (c) {
    case ErrorCode::malformed: return "malformed";
    case ErrorCode::oversized: return "oversized";
    case ErrorCode::unknown_type: return "unknown type";
    case ErrorCode::version: return "version";
    case ErrorCode::out_of_order: return "out of order";
    case ErrorCode::mismatch: return "mismatch";
    case ErrorCode::timeout: return "timeout";
    case ErrorCode::stopping: return "stopping";
    case ErrorCode::failed: return "failed";
  }
  return "unknown";
}

std::vector<std::uint8_t> encode(const Frame& frame) {
  Writer w;
  std::visit(
      [&](const auto& f) {
        using T = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<T, Hello>) {
          if (f.robot.size() > kMaxNameBytes || !is_name(f.robot)) throw std::invalid_argument(fmt::format("robot name '{}' cannot be sent", f.robot));
          w.put(static_cast<std::uint8_t>(FrameType::hello));
          w.put(f.version);
          w.put(static_cast<std::uint8_t>(f.role));
          w.put(f.precision_bytes);
          w.put(f.period_ns);
          w.put(f.joints);
          w.put(f.sample_values);
          w.put(f.output_values);
          w.put(static_cast<std::uint8_t>(f.robot.size()));
          w.bytes(f.robot);
        } else if constexpr (std::is_same_v<T, Request>) {
          w.put(static_cast<std::uint8_t>(FrameType::request));
          w.put(f.period);
          w.put(f.emulated_ps);
        } else if constexpr (std::is_same_v<T, Sample>) {
          w.put(static_cast<std::uint8_t>(FrameType::sample));
          w.put(f.period);
          w.values(f.values);
        } else if constexpr (std::is_same_v<T, Outputs>) {
          w.put(static_cast<std::uint8_t>(FrameType::outputs));
          w.put(f.period);
          w.put(f.emulated_ps);
          w.values(f.values);
        } else if constexpr (std::is_same_v<T, Error>) {
          // An error's text is for a log: cut, never refused, so an error can always be sent.
          const std::string_view text = std::string_view(f.text).substr(0, kMaxErrorTextBytes);
          w.put(static_cast<std::uint8_t>(FrameType::error));
          w.put(static_cast<std::uint16_t>(f.code));
          w.put(static_cast<std::uint16_t>(text.size()));
          w.bytes(text);
        } else if constexpr (std::is_same_v<T, Metric>) {
          for (const std::string* t : {&f.key, &f.label, &f.unit}) {
            if (t->size() > kMaxMetricTextBytes) throw std::invalid_argument(fmt::format("metric text '{}' is too long to send", *t));
          }
          if (f.key.empty() || !is_name(f.key) || f.decimals > 12 || !std::isfinite(f.value)) {
            throw std::invalid_argument(fmt::format("metric '{}' cannot be sent", f.key));
          }
          w.put(static_cast<std::uint8_t>(FrameType::metric));
          for (const std::string* t : {&f.key, &f.label, &f.unit}) {
            w.put(static_cast<std::uint8_t>(t->size()));
            w.bytes(*t);
          }
          w.put(f.decimals);
          w.put(f.value);
        } else {
          w.put(static_cast<std::uint8_t>(FrameType::bye));
          w.put(f.periods);
        }
      },
      frame);
  return std::move(w).framed();
}

void FrameDecoder::feed(std::span<const std::uint8_t> bytes) {
  // Compact before growing, so a long conversation's buffer stays as small as its largest frame.
  if (read_ > 0 && read_ == buffer_.size()) {
    buffer_.clear();
    read_ = 0;
  } else if (read_ > kMaxFrameBytes) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(read_));
    read_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

std::optional<Frame> FrameDecoder::next() {
  if (pending() < 4) return std::nullopt;
  std::uint32_t n;
  std::memcpy(&n, buffer_.data() + read_, 4);
  if (n == 0 || n > kMaxFrameBytes) {
    throw ProtocolError(ErrorCode::oversized, fmt::format("frame length {} (1 to {} bytes)", n, kMaxFrameBytes));
  }
  if (pending() < 4 + static_cast<std::size_t>(n)) return std::nullopt;
  const std::span<const std::uint8_t> frame(buffer_.data() + read_ + 4, n);
  Frame f = decode_body(frame);
  read_ += 4 + n;
  return f;
}

}  // namespace t800emu::host
