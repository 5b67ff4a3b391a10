#include "emulator/host/remote_plant.hpp"

#include <fmt/format.h>

namespace t800emu::host {

namespace {

std::string_view frame_name(const Frame& f) {
  static constexpr std::string_view names[] = {"hello", "request", "sample", "outputs", "error", "bye", "metric"};
  return names[f.index()];
}

// What in the plant's hello differs from the run's, or nothing.
std::string hello_mismatch(const Hello& run, const Hello& plant) {
  if (plant.role != Role::plant) return "the peer's hello does not say it is a plant";
  if (plant.robot != run.robot) return fmt::format("the plant is robot '{}', the run controls '{}'", plant.robot, run.robot);
  if (plant.joints != run.joints) return fmt::format("the plant has {} joints, the run's robot {}", plant.joints, run.joints);
  if (plant.sample_values != run.sample_values || plant.output_values != run.output_values) {
    return fmt::format("the plant sends {} sample values and takes {} outputs; the run's controller needs {} and gives {}",
                       plant.sample_values, plant.output_values, run.sample_values, run.output_values);
  }
  if (plant.period_ns != run.period_ns) return fmt::format("the plant's period is {} ns, the run's {} ns", plant.period_ns, run.period_ns);
  if (plant.precision_bytes != run.precision_bytes) {
    return fmt::format("the plant expects REAL{}, the run's controller is REAL{}", 8 * plant.precision_bytes, 8 * run.precision_bytes);
  }
  return {};
}

}  // namespace

RemotePlant::RemotePlant(Connection connection, const Hello& run, Pacing pacing, Timeouts timeouts)
    : connection_(std::move(connection)), run_(run), pacer_(pacing, static_cast<std::int64_t>(run.period_ns) * 1000), timeouts_(timeouts) {
  run_.role = Role::emulator;
  connection_.send(run_, timeouts_.send);
  const auto plant = expect<Hello>(timeouts_.hello, "its hello");
  if (plant.version != kProtocolVersion) {
    refuse(ErrorCode::version, fmt::format("the plant speaks protocol version {}, this emulator {}", plant.version, kProtocolVersion));
  }
  if (const auto why = hello_mismatch(run_, plant); !why.empty()) refuse(ErrorCode::mismatch, why);
}

Frame RemotePlant::expect_any(std::chrono::milliseconds timeout) {
  Frame f;
  try {
    f = connection_.receive(timeout);
  } catch (const ProtocolError& e) {
    connection_.refuse(e);
    throw;
  }
  if (auto* e = std::get_if<Error>(&f)) {
    connection_.close();
    throw PeerClosed(fmt::format("the plant reported an error ({}): {}", name_of(e->code), e->text));
  }
  return f;
}

template <class F>
F RemotePlant::expect(std::chrono::milliseconds timeout, const char* what) {
  Frame f = expect_any(timeout);
  if (!std::holds_alternative<F>(f)) refuse(ErrorCode::out_of_order, fmt::format("a {} frame where the emulator waits for {}", frame_name(f), what));
  return std::get<F>(f);
}

void RemotePlant::refuse(ErrorCode code, const std::string& why) {
  const ProtocolError fault(code, why);
  connection_.refuse(fault);
  throw fault;
}

std::vector<double> RemotePlant::sample(std::uint64_t k, std::int64_t t_ps) {
  pacer_.wait_for(t_ps);
  connection_.send(Request{k, t_ps}, timeouts_.send);
  auto s = expect<Sample>(timeouts_.sample, fmt::format("period {}'s sample", k).c_str());
  if (s.period != k) refuse(ErrorCode::out_of_order, fmt::format("a sample for period {} where period {}'s was asked for", s.period, k));
  if (s.values.size() != run_.sample_values) {
    refuse(ErrorCode::mismatch, fmt::format("period {}'s sample has {} values, the hello said {}", k, s.values.size(), run_.sample_values));
  }
  return std::move(s.values);
}

void RemotePlant::outputs(std::uint64_t k, std::int64_t t_ps, std::span<const double> values) {
  connection_.send(Outputs{k, t_ps, std::vector<double>(values.begin(), values.end())}, timeouts_.send);
}

std::vector<Metric> RemotePlant::finish(std::uint64_t periods) {
  connection_.send(Bye{periods}, timeouts_.send);
  std::vector<Metric> metrics;
  for (;;) {
    Frame f = expect_any(timeouts_.sample);
    if (auto* m = std::get_if<Metric>(&f)) {
      if (metrics.size() >= kMaxMetrics) refuse(ErrorCode::out_of_order, fmt::format("more than {} metrics", kMaxMetrics));
      metrics.push_back(std::move(*m));
    } else if (std::holds_alternative<Bye>(f)) {
      break;
    } else {
      refuse(ErrorCode::out_of_order, fmt::format("a {} frame after the emulator's bye (metrics, then bye, expected)", frame_name(f)));
    }
  }
  connection_.close();
  return metrics;
}

void RemotePlant::fail(ErrorCode code, const std::string& why) { connection_.refuse(ProtocolError(code, why)); }

}  // namespace t800emu::host
