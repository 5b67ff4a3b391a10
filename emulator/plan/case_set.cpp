#include "emulator/plan/case_set.hpp"

#include <cmath>

#include <fmt/format.h>

namespace t800emu::plan {
namespace {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::uint64_t family_cases(const Sweep& sweep, const Family& f) {
  const auto bound = [&](std::uint64_t a, std::uint64_t b) {
    if (a != 0 && b > sweep_limits::max_cases / a) {
      throw net::TopologyError(f.where, fmt::format("the sweep has more than {} cases", sweep_limits::max_cases));
    }
    return a * b;
  };
  std::uint64_t n = bound(sweep.topologies.size(), std::max<std::size_t>(1, sweep.cpu_speeds.size()));
  n = bound(n, std::max<std::size_t>(1, sweep.link_speeds.size()));
  for (const auto& a : f.axes) {
    if (!a.random()) n = bound(n, a.values.size());
  }
  return bound(n, f.samples);
}

}  // namespace

std::string number_text(double value) { return fmt::format("{}", value); }

double draw(const Axis& axis, std::uint64_t seed, std::uint64_t case_index, std::size_t axis_position) {
  std::uint64_t state = seed;
  state = splitmix64(state) ^ case_index;
  state = splitmix64(state) ^ axis_position;
  const double u = static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;  // [0, 1)
  if (axis.kind == Axis::Kind::log_uniform) {
    return std::exp(std::log(axis.low) + u * (std::log(axis.high) - std::log(axis.low)));
  }
  return axis.low + u * (axis.high - axis.low);
}

std::uint64_t case_count(const Sweep& sweep) {
  std::uint64_t n = 0;
  for (const auto& f : sweep.families) {
    n += family_cases(sweep, f);
    if (n > sweep_limits::max_cases) {
      throw net::TopologyError(f.where, fmt::format("the sweep has more than {} cases", sweep_limits::max_cases));
    }
  }
  return n;
}

std::vector<Case> expand(const Sweep& sweep) {
  std::vector<Case> out;
  out.reserve(case_count(sweep));
  for (std::size_t fi = 0; fi < sweep.families.size(); ++fi) {
    const Family& f = sweep.families[fi];
    const std::size_t cpus = std::max<std::size_t>(1, sweep.cpu_speeds.size());
    const std::size_t links = std::max<std::size_t>(1, sweep.link_speeds.size());
    std::vector<std::size_t> list_axes;
    for (std::size_t a = 0; a < f.axes.size(); ++a) {
      if (!f.axes[a].random()) list_axes.push_back(a);
    }
    for (std::size_t t = 0; t < sweep.topologies.size(); ++t) {
      for (std::size_t c = 0; c < cpus; ++c) {
        for (std::size_t l = 0; l < links; ++l) {
          std::vector<std::size_t> at(list_axes.size(), 0);  // an odometer, the last axis fastest
          for (;;) {
            for (std::uint64_t s = 0; s < f.samples; ++s) {
              Case k;
              k.index = out.size();
              k.family = fi;
              k.topology = t;
              k.cpu_speed = sweep.cpu_speeds.empty() ? nullptr : &sweep.cpu_speeds[c];
              k.link_speed = sweep.link_speeds.empty() ? nullptr : &sweep.link_speeds[l];
              std::size_t next_list = 0;
              for (std::size_t a = 0; a < f.axes.size(); ++a) {
                const Axis& axis = f.axes[a];
                if (axis.random()) {
                  k.settings.push_back({axis.name, number_text(draw(axis, sweep.seed, k.index, a)), axis.where, axis.name_where});
                  continue;
                }
                const std::size_t v = at[next_list++];
                k.settings.push_back({axis.name, axis.values[v], v < axis.value_where.size() ? axis.value_where[v] : axis.where,
                                      axis.name_where});
              }
              out.push_back(std::move(k));
            }
            std::size_t d = at.size();
            while (d > 0 && ++at[d - 1] == f.axes[list_axes[d - 1]].values.size()) at[--d] = 0;
            if (d == 0) break;
          }
        }
      }
    }
  }
  return out;
}

}  // namespace t800emu::plan
