#pragma once
//! \file parallel.h
//! The one way libtuft and its front ends run independent work on several threads: plain
//! std::threads started for the call and joined before it returns, the calling thread working
//! too. Nothing is shared between calls, so any thread may call these at any time. An
//! exception thrown by the work is never lost and never leaves a thread running: it is
//! rethrown on the calling thread once every worker has stopped.

#include <cstddef>
#include <functional>

namespace tuft {

//! How many workers parallelChunks uses for `count` items: `threads`, or every hardware
//! thread when `threads` <= 0 (std::thread::hardware_concurrency(), 1 when that is unknown),
//! but no more than count / minChunk (a `minChunk` of 0 counts as 1) and at least 1.
std::size_t parallelWorkers(std::size_t count, int threads, std::size_t minChunk = 1);

//! Runs body(begin, end) over [0, count) split into W = parallelWorkers(count, threads,
//! minChunk) contiguous chunks, chunk w being [count w / W, count (w + 1) / W), each on its
//! own worker (chunk 0 on the calling thread; with W = 1 no thread is started). For work whose
//! items cost about the same and write disjoint ranges, such as the tufts of a sweep; a
//! `minChunk` keeps small jobs on fewer threads. Every chunk runs to its end even when
//! another throws; once all have stopped, the exception of the lowest chunk that threw is
//! rethrown (the others are dropped). A thread the system cannot start leaves its chunk to
//! the calling thread.
void parallelChunks(std::size_t count, int threads,
                    const std::function<void(std::size_t begin, std::size_t end)>& body,
                    std::size_t minChunk = 1);

//! Runs work(i) for every i in [0, count) on up to `threads` workers (<= 0: every hardware
//! thread, as parallelWorkers), never more than count, the calling thread one of them. Indices
//! are handed out one at a time in increasing order, so that items of uneven cost spread over
//! the workers. Once an item has thrown, the workers take no new items (those already taken
//! finish); when every worker has stopped, the first exception thrown is rethrown. With one worker
//! the items run in order on the calling thread and the first exception ends the loop at once.
void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t i)>& work);

} // namespace tuft
