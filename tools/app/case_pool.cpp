#include "tools/app/case_pool.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>

#include "occam_kernels/programs/shipped.hpp"

namespace t800emu::app {

std::vector<plan::CaseResult> CasePool::run_all(const std::vector<std::uint64_t>& indices, unsigned jobs,
                                                const std::atomic<bool>& stop) const {
  std::vector<std::optional<plan::CaseResult>> done(indices.size());
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  std::size_t emitted = 0, finished = 0;
  std::exception_ptr error;
  const auto work = [&] {
    try {
      session::Registry registry;  // one per thread: nothing is shared while cases run
      kernels::register_shipped(registry);
      for (;;) {
        if (stop.load()) return;
        const std::size_t i = next.fetch_add(1);
        if (i >= indices.size()) return;
        std::optional<plan::CaseResult> r = run(registry, indices[i]);
        if (!r) return;  // dropped at a stop
        const std::lock_guard<std::mutex> hold(lock);
        done[i] = std::move(r);
        ++finished;
        while (emitted < done.size() && done[emitted]) {
          if (in_order) in_order(indices[emitted], *done[emitted]);
          ++emitted;
        }
        if (progress) progress(finished);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> hold(lock);
      if (!error) error = std::current_exception();
    }
  };
  const unsigned n = std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(std::max<std::size_t>(1, indices.size()))));
  std::vector<std::thread> threads;
  for (unsigned t = 1; t < n; ++t) threads.emplace_back(work);
  work();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  std::vector<plan::CaseResult> out;
  for (std::size_t i = 0; i < emitted; ++i) out.push_back(std::move(*done[i]));
  return out;
}

}  // namespace t800emu::app
