// tuft/parallel.h: how work is split, that every item runs once, and which exception comes
// back once every worker has stopped.
#include "tuft/parallel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using namespace tuft;

namespace {

// The chunks a call hands to its body, sorted.
std::vector<std::pair<std::size_t, std::size_t>> chunksOf(std::size_t count, int threads,
                                                          std::size_t minChunk) {
  std::vector<std::pair<std::size_t, std::size_t>> chunks;
  std::mutex mutex;
  parallelChunks(
      count, threads,
      [&](std::size_t begin, std::size_t end) {
        const std::lock_guard<std::mutex> lock(mutex);
        chunks.emplace_back(begin, end);
      },
      minChunk);
  std::sort(chunks.begin(), chunks.end());
  return chunks;
}

} // namespace

TEST(ParallelWorkers, FollowsThreadsCountAndMinimumChunk) {
  EXPECT_EQ(parallelWorkers(100, 4), 4u);
  EXPECT_EQ(parallelWorkers(3, 4), 3u);        // never more workers than items
  EXPECT_EQ(parallelWorkers(0, 4), 1u);        // at least one
  EXPECT_EQ(parallelWorkers(100, 4, 32), 3u);  // 100 / 32 = 3
  EXPECT_EQ(parallelWorkers(63, 4, 32), 1u);   // 63 / 32 = 1: stays on the calling thread
  EXPECT_EQ(parallelWorkers(1000, 8, 32), 8u); // 1000 / 32 = 31 > 8
  EXPECT_EQ(parallelWorkers(10, 4, 0), 4u);    // a minimum chunk of 0 counts as 1
  const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
  EXPECT_EQ(parallelWorkers(1'000'000, 0), hardware);
  EXPECT_EQ(parallelWorkers(1'000'000, -3), hardware);
}

TEST(ParallelChunks, SplitsIntoContiguousChunksOfNearlyEqualSize) {
  // 10 items on 4 workers: [10 w / 4, 10 (w + 1) / 4) = [0,2) [2,5) [5,7) [7,10).
  using Chunks = std::vector<std::pair<std::size_t, std::size_t>>;
  EXPECT_EQ(chunksOf(10, 4, 1), (Chunks{{0, 2}, {2, 5}, {5, 7}, {7, 10}}));
  // 100 items, 4 threads, at least 32 per worker: 3 workers, [0,33) [33,66) [66,100).
  EXPECT_EQ(chunksOf(100, 4, 32), (Chunks{{0, 33}, {33, 66}, {66, 100}}));
  // Small and empty jobs: one call with everything.
  EXPECT_EQ(chunksOf(31, 4, 32), (Chunks{{0, 31}}));
  EXPECT_EQ(chunksOf(0, 4, 1), (Chunks{{0, 0}}));
  EXPECT_EQ(chunksOf(5, 1, 1), (Chunks{{0, 5}}));
}

TEST(ParallelChunks, RunsChunkZeroOnTheCallingThreadAndTheOthersOnTheirOwn) {
  std::vector<std::thread::id> ids(4);
  parallelChunks(4, 4,
                 [&](std::size_t begin, std::size_t) { ids[begin] = std::this_thread::get_id(); });
  EXPECT_EQ(ids[0], std::this_thread::get_id());
  for (std::size_t i = 1; i < ids.size(); ++i) {
    EXPECT_NE(ids[i], std::this_thread::get_id()) << i;
    for (std::size_t k = 0; k < i; ++k) EXPECT_NE(ids[i], ids[k]) << i << " " << k;
  }
}

TEST(ParallelChunks, RethrowsTheLowestChunksExceptionAfterEveryChunkFinished) {
  // Chunks 1 and 3 of 4 throw; chunk 3 throws at once, chunk 1 only after a while, so the
  // first exception in time is chunk 3's: the one rethrown is still chunk 1's. Every chunk
  // runs to its end.
  std::atomic<int> finished{0};
  try {
    parallelChunks(8, 4, [&](std::size_t begin, std::size_t) {
      if (begin == 2) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        ++finished;
        throw std::runtime_error("chunk 1");
      }
      if (begin == 6) {
        ++finished;
        throw std::runtime_error("chunk 3");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      ++finished;
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "chunk 1");
  }
  EXPECT_EQ(finished.load(), 4);
}

TEST(ParallelChunks, SerialJobsPassTheExceptionOn) {
  EXPECT_THROW(parallelChunks(
                   3, 4, [](std::size_t, std::size_t) { throw std::logic_error("x"); }, 32),
               std::logic_error);
}

TEST(ParallelFor, RunsEveryIndexExactlyOnce) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> runs(1000);
    parallelFor(runs.size(), threads, [&](std::size_t i) { ++runs[i]; });
    for (std::size_t i = 0; i < runs.size(); ++i)
      ASSERT_EQ(runs[i].load(), 1) << "index " << i << ", " << threads << " threads";
  }
  int calls = 0;
  parallelFor(0, 4, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, OneWorkerRunsInOrderAndStopsAtTheFirstException) {
  std::vector<std::size_t> order;
  try {
    parallelFor(10, 1, [&](std::size_t i) {
      order.push_back(i);
      if (i == 4) throw std::runtime_error("item " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 4");
  }
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(ParallelFor, RethrowsTheFirstExceptionOnceEveryWorkerStopped) {
  // Item 0 throws at once; the others take 20 ms each. The workers take no new item after the
  // failure, so far fewer than the 400 items run, and none is still running when the
  // exception comes back.
  std::atomic<int> running{0}, started{0};
  try {
    parallelFor(400, 4, [&](std::size_t i) {
      ++started;
      if (i == 0) throw std::runtime_error("item 0");
      ++running;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      --running;
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 0");
  }
  EXPECT_EQ(running.load(), 0);
  EXPECT_LT(started.load(), 400);
}
