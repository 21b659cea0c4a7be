// The batch's thread pool: work items 0..count-1 run on `jobs` std::threads, and their
// results are handed to `sink` on the calling thread strictly in item order, each as soon as
// it and every item before it are done ("ordered flush of the finished prefix"). So output
// order never depends on the number of threads or on timing.
#pragma once
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace sinew::cli::batch {

/// `work` must not throw. When `*stop` turns true, no new item starts; items already running
/// finish and the finished prefix is still flushed. Returns the number of items flushed.
/// `tick(flushed)` runs on the calling thread after each flush and about every 100 ms.
template <class T>
size_t run_ordered(size_t count, unsigned jobs, const std::function<T(size_t)>& work,
                   const std::function<void(size_t, T&&)>& sink,
                   const std::function<void(size_t)>& tick, const std::atomic<bool>* stop) {
  std::vector<std::optional<T>> slots(count);
  std::mutex mutex;
  std::condition_variable ready;
  size_t next = 0, finished = 0;  // guarded by mutex: items claimed, items done
  auto stopped = [&] { return stop && stop->load(); };
  auto worker = [&] {
    for (;;) {
      size_t i = 0;
      {
        std::lock_guard lock(mutex);
        if (stopped() || next >= count) return;
        i = next++;
      }
      T result = work(i);
      {
        std::lock_guard lock(mutex);
        slots[i] = std::move(result);
        ++finished;
      }
      ready.notify_all();
    }
  };
  std::vector<std::thread> threads;
  unsigned n =
      std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(std::max<size_t>(count, 1))));
  for (unsigned t = 0; t < n; ++t) threads.emplace_back(worker);
  size_t flushed = 0;
  for (;;) {
    std::optional<T> item;
    {
      std::unique_lock lock(mutex);
      ready.wait_for(lock, std::chrono::milliseconds(100), [&] {
        return (flushed < count && slots[flushed].has_value()) || finished == next;
      });
      if (flushed < count && slots[flushed]) {
        item = std::move(slots[flushed]);
        slots[flushed].reset();
      } else if (finished == next && (next >= count || stopped())) {
        break;  // nothing running and nothing more will start
      }
    }
    if (item) {
      sink(flushed, std::move(*item));
      ++flushed;
    }
    tick(flushed);
  }
  for (auto& t : threads) t.join();
  return flushed;
}

}  // namespace sinew::cli::batch
