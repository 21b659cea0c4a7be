// The ordered thread pool: every item once, flushed in item order, whatever the threads.
#include <catch2/catch.hpp>
#include <thread>

#include "batch/batch_pool.hpp"

using sinew::cli::batch::run_ordered;

namespace {

std::vector<size_t> run(size_t count, unsigned jobs, const std::atomic<bool>* stop,
                        std::atomic<size_t>* calls = nullptr) {
  std::vector<size_t> order;
  std::function<size_t(size_t)> work = [&](size_t i) {
    if (calls) ++*calls;
    // Later items finish first: uneven work makes out-of-order completion likely.
    std::this_thread::sleep_for(std::chrono::microseconds((count - i) % 7 * 200));
    return i * 10;
  };
  std::function<void(size_t, size_t &&)> sink = [&](size_t i, size_t&& v) {
    CHECK(v == i * 10);
    order.push_back(i);
  };
  std::function<void(size_t)> tick = [](size_t) {};
  size_t flushed = run_ordered<size_t>(count, jobs, work, sink, tick, stop);
  CHECK(flushed == order.size());
  return order;
}

}  // namespace

TEST_CASE("items are flushed once each, in order, for 1, 2 and 4 threads", "[batch][pool]") {
  for (unsigned jobs : {1u, 2u, 4u}) {
    auto order = run(50, jobs, nullptr);
    REQUIRE(order.size() == 50);
    for (size_t i = 0; i < order.size(); ++i) CHECK(order[i] == i);
  }
}

TEST_CASE("no items, more threads than items", "[batch][pool]") {
  CHECK(run(0, 4, nullptr).empty());
  CHECK(run(2, 8, nullptr).size() == 2);
}

TEST_CASE("a stop before the start runs nothing; the flushed prefix is whole", "[batch][pool]") {
  std::atomic<bool> stop{true};
  std::atomic<size_t> calls{0};
  CHECK(run(10, 2, &stop, &calls).empty());
  CHECK(calls == 0);
}
