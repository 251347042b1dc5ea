#include "tuft/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace tuft {

namespace {

std::size_t hardwareThreads(int threads) {
  if (threads > 0) return static_cast<std::size_t>(threads);
  return std::max(1u, std::thread::hardware_concurrency());
}

// Starts `workers - 1` threads running run(w) for w = 1..workers-1, runs run(0) on the calling
// thread, then whatever could not be started, and joins every thread. `run` catches what the
// work throws itself.
template <class Run> void runWorkers(std::size_t workers, const Run& run) {
  std::vector<std::thread> pool;
  std::vector<std::size_t> notStarted;
  pool.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) {
    try {
      pool.emplace_back(run, w);
    } catch (const std::system_error&) {
      notStarted.push_back(w);
    }
  }
  run(std::size_t(0));
  for (std::size_t w : notStarted) run(w);
  for (std::thread& t : pool) t.join();
}

} // namespace

std::size_t parallelWorkers(std::size_t count, int threads, std::size_t minChunk) {
  const std::size_t most = count / std::max<std::size_t>(1, minChunk);
  return std::max<std::size_t>(1, std::min(hardwareThreads(threads), most));
}

void parallelChunks(std::size_t count, int threads,
                    const std::function<void(std::size_t begin, std::size_t end)>& body,
                    std::size_t minChunk) {
  const std::size_t workers = parallelWorkers(count, threads, minChunk);
  if (workers <= 1) {
    body(0, count);
    return;
  }
  std::vector<std::exception_ptr> errors(workers);
  runWorkers(workers, [&](std::size_t w) {
    try {
      body(count * w / workers, count * (w + 1) / workers);
    } catch (...) {
      errors[w] = std::current_exception();
    }
  });
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t i)>& work) {
  const std::size_t workers = std::min(hardwareThreads(threads), count);
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) work(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex errorMutex;
  runWorkers(workers, [&](std::size_t) {
    while (!stop.load(std::memory_order_relaxed)) {
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        work(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(errorMutex);
        if (!error) error = std::current_exception();
        stop = true;
        return;
      }
    }
  });
  if (error) std::rethrow_exception(error);
}

} // namespace tuft
