#include "emulator/host/pacing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

namespace t800emu::host {

Pacing pacing_from(const std::string& name) {
  if (name == "lockstep") return Pacing::lockstep;
  if (name == "realtime") return Pacing::realtime;
  throw std::invalid_argument("pacing '" + name + "' (expected lockstep or realtime)");
}

Pacer::Pacer(Pacing pacing, std::int64_t period_ps) : pacing_(pacing), period_ps_(period_ps) {}

void Pacer::wait_for(std::int64_t t_ps) {
  ++requests_;
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {  // the first request fixes emulated time 0 on the host's clock
    started_ = true;
    start_ = now - std::chrono::nanoseconds(t_ps / 1000);
  }
  if (pacing_ == Pacing::lockstep) {
    ++lag_bins_[0];
    return;
  }
  const auto due = start_ + std::chrono::nanoseconds(t_ps / 1000);
  if (now < due) {
    boost::asio::io_context io;
    boost::asio::steady_timer timer(io, due);
    timer.wait();  // wakes at or after `due`: how far after is the host's scheduling, the lag
  }
  const auto lag = std::chrono::steady_clock::now() - due;
  const auto lag_us = static_cast<std::uint64_t>(std::max<std::int64_t>(0, std::chrono::duration_cast<std::chrono::microseconds>(lag).count()));
  const auto bin = static_cast<std::uint32_t>(std::min<std::uint64_t>(lag_us, kBins));
  ++lag_bins_[bin];
  worst_us_ = std::max(worst_us_, bin);
  if (static_cast<double>(lag_us) * 1e6 > static_cast<double>(period_ps_)) ++overruns_;
}

std::uint32_t Pacer::lag_us(double p) const {
  if (requests_ == 0) return 0;
  const auto need = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(requests_)));
  std::uint64_t seen = 0;
  for (std::uint32_t b = 0; b <= kBins; ++b) {
    seen += lag_bins_[b];
    if (seen >= need && seen > 0) return b;
  }
  return kBins;
}

}  // namespace t800emu::host
