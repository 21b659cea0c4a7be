// The topology study's sweeps through the `sinew` binary, as a user runs them (issue: "a
// solver you can trust on every variant"): +-2 mm on the four least certain placements of
// studies/extensor/finger.sinew. newton must solve every sample and every batch run, and
// agree with relax run to 1e-6 N within 1e-4 N on every strand of every case.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

#include "test/common/run_sinew.hpp"

namespace {

using sinew_test::run;

const std::string kModel = std::string(SINEW_SOURCE_DIR) + "/studies/extensor/finger.sinew";
const std::string kTable = std::string(SINEW_SOURCE_DIR) + "/studies/extensor/paper_table.csv";
const std::string kFindings = std::string(SINEW_SOURCE_DIR) + "/studies/extensor/findings.json";

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

using Key = std::tuple<std::string, std::string, std::string>;  // (variant+params, case, element)

/// (variant and param cells, case, element) -> tension (N) of the converged rows of a batch
/// CSV (its `#` plan line skipped); `failed` counts the rows that did not converge.
std::map<Key, double> tensions(const std::string& csv, int& failed) {
  std::map<Key, double> out;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {
  }
  const auto head = split_csv(line);
  auto at = [&](const char* name) {
    return static_cast<size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const size_t case_col = at("case"), element = at("element"), tension = at("tension_N"),
               converged = at("converged");
  REQUIRE(converged < head.size());
  while (std::getline(in, line)) {
    const auto f = split_csv(line);
    if (f.size() != head.size()) continue;
    if (f[converged] != "true") {
      ++failed;
      continue;
    }
    std::string where;
    for (size_t i = 0; i < head.size(); ++i)
      if (head[i].rfind("variant.", 0) == 0 || head[i].rfind("param.", 0) == 0) where += f[i] + ",";
    if (!f[tension].empty()) out[{where, f[case_col], f[element]}] = std::stod(f[tension]);
  }
  return out;
}

/// element -> tension (N) of `run --format csv` output.
std::map<std::string, double> by_element(const std::string& csv) {
  std::map<std::string, double> out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const auto head = split_csv(line);
  const auto at = [&](const char* name) {
    return static_cast<size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const size_t element = at("element"), tension = at("tension_N");
  REQUIRE(tension < head.size());
  while (std::getline(in, line)) {
    const auto cells = split_csv(line);
    out[cells.at(element)] = std::stod(cells.at(tension));
  }
  return out;
}

// 400 runs: 5 x 5 x 4 x 2 placements, both topologies. relax is checked on a subset (48 runs:
// the corners and centre of F), relax to 1e-6 N being ~500 times slower than newton here.
const std::string kGrid =
    "--variant topology=all --param shift_F=-2mm:2mm:5 --param shift_G=-2mm:2mm:5 --param "
    "shift_B=-2mm:2mm:4 --param shift_I=-2mm,2mm";
const std::string kSubset =
    "--variant topology=all --param shift_F=-2mm,0mm,2mm --param shift_G=-2mm,2mm --param "
    "shift_B=-2mm,2mm --param shift_I=-2mm,2mm";

}  // namespace

TEST_CASE("compare --samples 100 at +-2 mm: newton solves every sample", "[extensor][sweep]") {
  const auto r =
      run("compare '" + kModel + "' --reference '" + kTable +
          "' --model1 topology=winslow --model2 topology=garcia_elias --findings '" + kFindings +
          "' --solver newton --samples 100 --seed 7 --perturb shift_F --perturb "
          "shift_G --perturb shift_B --perturb shift_I --format json");
  INFO(r.err);
  CHECK(r.exit == 0);
  CHECK(r.out.find("\"failed\": 0") != std::string::npos);
  CHECK(r.out.find("\"slips_below_inputs\": {") != std::string::npos);  // all 15 counted
}

TEST_CASE("a 400-run batch at +-2 mm: newton solves every run, as relax at 1e-6 N does",
          "[extensor][sweep]") {
  const auto dir = sinew_test::scratch();
  const auto newton = run("batch '" + kModel + "' " + kGrid + " --solver newton -o '" +
                          (dir / "newton.csv").string() + "'");
  INFO(newton.err);
  REQUIRE(newton.exit == 0);
  run("batch '" + kModel + "' " + kSubset + " --solver relax --threshold 1e-6 -o '" +
      (dir / "relax.csv").string() + "'");
  int newton_failed = 0, relax_failed = 0;
  const auto a = tensions(sinew_test::slurp(dir / "newton.csv"), newton_failed);
  const auto b = tensions(sinew_test::slurp(dir / "relax.csv"), relax_failed);
  CHECK(newton_failed == 0);
  REQUIRE(a.size() >= 400 * 3 * 20);
  // relax cannot reach 1e-6 N within its 200000 iterations where a node is nearly unloaded
  // (Case III's G): those rows are left out and counted, never compared.
  INFO("relax rows not converged: " << relax_failed);
  CHECK(relax_failed * 10 < static_cast<int>(b.size()));
  double worst = 0;
  size_t compared = 0;
  for (const auto& [key, t] : b) {
    const auto it = a.find(key);
    REQUIRE(it != a.end());
    worst = std::max(worst, std::abs(t - it->second));
    ++compared;
  }
  INFO("largest difference " << worst << " N over " << compared << " strands");
  CHECK(compared >= 40 * 3 * 20);
  CHECK(worst < 1e-4);
}

// Placements far outside +-2 mm that newton once called mechanisms while relax solved them:
// a slack node only touching the phalanx (ulnar.F, +-6 mm, Case II) and a node sliding along
// it between two 0.157 N strands (ulnar.G, +-10 mm, Case II). Both solve, as relax does.
TEST_CASE("extensor Model 2 at wide offsets: no false mechanism at a contact node",
          "[extensor][sweep]") {
  for (const std::string sets :
       {"--set shift_F=-1.504019mm --set shift_G=-5.959680mm --set shift_B=4.157970mm --set "
        "shift_I=5.308359mm",
        "--set shift_F=-1.383345mm --set shift_G=8.731199mm --set shift_B=-9.801840mm --set "
        "shift_I=-6.742525mm"}) {
    CAPTURE(sets);
    const auto r = run("run '" + kModel + "' --variant topology=garcia_elias --case II " + sets);
    INFO(r.err);
    CHECK(r.exit == 0);
    CHECK(r.err.find("S7002") == std::string::npos);
  }
}

namespace {

// `sinew ARGS` (a run with --format csv) solved by newton and by relax to `threshold` (N)
// both exit 0 and give every element's tension within `margin` (N).
void check_newton_matches_relax(const std::string& args, const std::string& threshold,
                                double margin) {
  const auto newton = run(args);
  INFO(newton.err);
  REQUIRE(newton.exit == 0);
  const auto relax = run(args + " --solver relax --threshold " + threshold);
  INFO(relax.err);
  REQUIRE(relax.exit == 0);
  const auto a = by_element(newton.out), b = by_element(relax.out);
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() >= 20);
  double worst = 0;
  for (const auto& [name, t] : a) worst = std::max(worst, std::abs(t - b.at(name)));
  INFO("largest difference " << worst << " N");
  CHECK(worst < margin);
}

}  // namespace

// The slack/taut kink reproducer (Model 2, Case III, +-10 mm): the interossei at 0 N leave G
// and I held only by strands ending at their rest length (a few 1e-12 N). newton's direct
// solve converges (28 iterations when measured) and agrees with relax run to 1e-6 N within
// 1e-5 N on every element (1.7e-7 N measured).
TEST_CASE("extensor Model 2 Case III with strands at their rest length: newton agrees with relax",
          "[extensor][sweep]") {
  const std::string args = "run '" + kModel +
                           "' --variant topology=garcia_elias --case III --format csv --set "
                           "shift_F=5.257703mm --set shift_G=-2.619661mm --set "
                           "shift_B=-9.748480mm --set shift_I=-2.206231mm";
  check_newton_matches_relax(args, "1e-6", 1e-5);
}

// The last +-20 mm failure of seed 31 (sample 176, Model 2, Case II): both AF strands end at
// their rest length (T ~ 4e-7 N), so the soft direction they hold has a stiffness of ~1e-8
// N/mm beside 1e6 N/mm elsewhere. newton's pivot test once called that positive definite
// Hessian indefinite (pivots 3e-13 apart), fell back to the damped PSD model every other
// iteration and crawled to the cap (1.3e-7 N after 500). It converges now, to relax's answer.
TEST_CASE("extensor Model 2 Case II at +-20 mm, AF at its rest length: newton agrees with relax",
          "[extensor][sweep]") {
  const std::string args = "run '" + kModel +
                           "' --variant topology=garcia_elias --case II --format csv --set "
                           "shift_F=19.707309mm --set shift_G=0.195532mm --set "
                           "shift_B=-11.766798mm --set shift_I=14.403841mm";
  check_newton_matches_relax(args, "1e-5", 1e-4);  // 2.0e-5 N measured (relax's threshold)
}

// The topology study's family at +-10 mm (docs/physics.md, "Stalls at +-10 mm"): of 150 seeded
// samples (seed 22) two failed (samples 100, Case III, and 133, Case II: S7001, never a wrong
// answer) until newton's Hessian let the sphere wraps' plane turn and its steps held idle nodes.
// Two others (6 and 54, Case I) "converged" with the interosseous insertion I 0.9 mm inside
// the MCP sphere its muscle wraps (S7010: the wrap dropped, an artefact) until an end on its
// surface started its wrap there (geometry/wrap.cpp); now they fail, told why: I is pulled
// onto the sphere.
TEST_CASE("compare --samples 150 at +-10 mm (seed 22): every sample solved but two, told why",
          "[extensor][sweep]") {
  const auto r = run("compare '" + kModel + "' --reference '" + kTable +
                     "' --model1 topology=winslow --model2 topology=garcia_elias --solver newton "
                     "--samples 150 --amplitude 10 --seed 22 --perturb shift_F --perturb shift_G "
                     "--perturb shift_B --perturb shift_I --format json");
  INFO(r.err);
  const auto at = r.out.find("\"failed\": ");
  REQUIRE(at != std::string::npos);
  const int failed = std::stoi(r.out.substr(at + 10));
  CHECK(failed <= 2);
  const auto one = run("run '" + kModel +
                       "' --variant topology=garcia_elias --case I --set shift_F=8.690175mm --set "
                       "shift_G=-9.806237mm --set shift_B=-0.388458mm --set shift_I=0.286053mm");
  CHECK(one.exit == 3);
  CHECK(one.err.find("S7001") != std::string::npos);
  CHECK(one.err.find("is on sphere `MCPs`") != std::string::npos);
  CHECK(one.err.find("segment 0 of `DI` wraps") != std::string::npos);
}

// Placements at +-12 mm where newton once stepped an end of DI and PI into the MCP sphere,
// whose wrap is then dropped (S7010), and converged there: 1.5-5.7 N away from relax's
// equilibrium over the sphere. Its line search now cuts such steps back (runtime/newton.cpp):
// newton and relax at 1e-6 N agree on every strand of every case.
TEST_CASE("extensor Model 2 at +-12 mm: newton and relax find the same equilibrium",
          "[extensor][sweep]") {
  for (const std::string sets :
       {"--param shift_F=-4.178282mm --param shift_G=-5.431557mm --param shift_B=-5.068164mm "
        "--param shift_I=0.008379mm",
        "--param shift_F=10.262331mm --param shift_G=-5.885678mm --param shift_B=-2.146281mm "
        "--param shift_I=9.103053mm",
        "--param shift_F=11.921444mm --param shift_G=-8.123293mm --param shift_B=-10.834748mm "
        "--param shift_I=11.680779mm"}) {
    INFO(sets);
    const auto dir = sinew_test::scratch();
    const std::string base = "batch '" + kModel + "' --variant topology=garcia_elias " + sets;
    const auto newton = run(base + " --solver newton -o '" + (dir / "newton.csv").string() + "'");
    INFO(newton.err);
    REQUIRE(newton.exit == 0);
    run(base + " --solver relax --threshold 1e-6 -o '" + (dir / "relax.csv").string() + "'");
    int newton_failed = 0, relax_failed = 0;
    const auto a = tensions(sinew_test::slurp(dir / "newton.csv"), newton_failed);
    const auto b = tensions(sinew_test::slurp(dir / "relax.csv"), relax_failed);
    CHECK(newton_failed == 0);
    CHECK(relax_failed == 0);
    REQUIRE(b.size() == a.size());
    double worst = 0;
    for (const auto& [key, t] : b) worst = std::max(worst, std::abs(t - a.at(key)));
    INFO("largest difference " << worst << " N over " << b.size() << " strands");
    CHECK(worst < 1e-4);
  }
}
