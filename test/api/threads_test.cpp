// One compiled model shared read-only by many threads, each with its own Solver (and plain
// Model::solve calls): every thread gets the results a single thread gets, bit for bit.
#include <catch2/catch.hpp>
#include <thread>

#include "sinew/sinew.hpp"
#include "test/api/junction.hpp"

TEST_CASE("api threads: a shared model, a solver per thread, the same answers") {
  sinew::Compilation c = sinew::compile_string(kJunction, "junction.sinew");
  REQUIRE(c);
  constexpr int kSolves = 60;
  auto run = [&](std::vector<double>& out) {
    sinew::Solver solver(c.model);
    for (int k = 0; k < kSolves; ++k) {
      solver.set_force("EC", 1 + k);
      sinew::Result r = solver.solve();
      out.push_back(r.converged ? r.tension("CS") : -1);
      out.push_back(c.model->solve().tension("LR"));
    }
  };
  std::vector<double> alone;
  run(alone);
  std::vector<std::vector<double>> each(4);
  std::vector<std::thread> threads;
  for (auto& out : each) threads.emplace_back(run, std::ref(out));
  for (auto& t : threads) t.join();
  for (const auto& out : each) CHECK(out == alone);
}
