// The batch's thread pool: work items 0..count-1 run on `jobs` std::threads, and their
// results are handed to `sink` on the calling thread strictly in item order, each as soon as
// it and every item before it are done ("ordered flush of the finished prefix"). So output
// order never depends on the number of threads or on timing.
//
// Memory does not grow with `count`: only items in a window ahead of the flushed prefix run
// or wait to be flushed (a slow item holds the others back instead of piling up results),
// so a plan of 10^8 runs costs no more than one of 10.
#pragma once
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace sinew::cli::batch {

/// `work` must not throw. When `*stop` turns true (it may be set by `sink`), no new item
/// starts; items already running finish and the finished prefix is still flushed. Returns the
/// number of items flushed. `tick(flushed)` runs on the calling thread at the start, after
/// each flush and about every 100 ms.
template <class T>
size_t run_ordered(size_t count, unsigned jobs, const std::function<T(size_t)>& work,
                   const std::function<void(size_t, T&&)>& sink,
                   const std::function<void(size_t)>& tick, const std::atomic<bool>* stop) {
  std::map<size_t, T> done;  // finished, not yet flushed
  std::mutex mutex;
  std::condition_variable ready, room;
  size_t next = 0, finished = 0, flushed = 0;  // guarded by mutex
  bool closing = false;
  unsigned n =
      std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(std::max<size_t>(count, 1))));
  const size_t window = std::max<size_t>(64, 16 * size_t{n});
  auto stopped = [&] { return stop && stop->load(); };
  auto worker = [&] {
    for (;;) {
      size_t i = 0;
      {
        std::unique_lock lock(mutex);
        room.wait(lock, [&] { return closing || stopped() || next < flushed + window; });
        if (closing || stopped() || next >= count) return;
        i = next++;
      }
      T result = work(i);
      {
        std::lock_guard lock(mutex);
        done.emplace(i, std::move(result));
        ++finished;
      }
      ready.notify_all();
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < n; ++t) threads.emplace_back(worker);
  tick(0);  // at once, before the first item is done (a progress log shows the batch started)
  for (;;) {
    std::optional<T> item;
    size_t index = 0;
    {
      std::unique_lock lock(mutex);
      // Wake for the next item in order, or for the end (nothing running, nothing to start).
      // Not for "nothing running" alone: between a worker's items that holds too, and on a
      // busy machine the worker may wait long for a core while this thread spins.
      ready.wait_for(lock, std::chrono::milliseconds(100), [&] {
        return (!done.empty() && done.begin()->first == flushed) ||
               (finished == next && (next >= count || stopped()));
      });
      if (!done.empty() && done.begin()->first == flushed) {
        index = flushed;
        item = std::move(done.begin()->second);
        done.erase(done.begin());
      } else if (finished == next && (next >= count || stopped())) {
        closing = true;
        break;  // nothing running and nothing more will start
      }
    }
    if (item) {
      sink(index, std::move(*item));
      {
        std::lock_guard lock(mutex);
        ++flushed;
      }
      room.notify_all();
    }
    tick(flushed);
  }
  room.notify_all();
  for (auto& t : threads) t.join();
  return flushed;
}

}  // namespace sinew::cli::batch
