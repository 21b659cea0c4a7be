// The sinew binary with hostile numbers: NaN and infinite `--set` values are errors with a
// code (exit 1 or 2), and no "nan" or "inf" ever reaches a result table; a load with no
// equilibrium is exit 3 with a diagnostic.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "test/common/run_sinew.hpp"

namespace fs = std::filesystem;

namespace {

using sinew_test::Outcome;
using sinew_test::scratch;
using sinew_test::slurp;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

Outcome sinew(const std::string& args) { return sinew_test::run(args); }

bool has_code(const std::string& text) {
  return std::regex_search(text, std::regex("[EWS][0-9]{4}"));
}
bool has_non_finite(const std::string& text) {
  return std::regex_search(text, std::regex("\\b(nan|-?inf|infinity)\\b", std::regex::icase));
}

const char* kParamModel =
    "param len = 50 mm\n"
    "A = JOINT 0 0 0 1 /GROUNDED\n"
    "B = JOINT 60 0 0 1 /GROUNDED\n"
    "C = JOINT 30 -20 0 1\n"
    "AC = TENDON A C len 1e9 0.5\n"
    "BC = TENDON B C len 1e9 0.5\n";

}  // namespace

TEST_CASE("sinew run with a NaN or infinite --set is an error with a code", "[hostile][cli]") {
  const fs::path model = write("param.sinew", kParamModel);
  for (const std::string value : {"nan", "inf", "-inf", "1e999", "1e999mm", "0/0"}) {
    const Outcome o = sinew("run '" + model.string() + "' --set 'len=" + value + "' --format json");
    INFO("--set len=" << value << "\nexit " << o.exit << "\n" << o.err);
    CHECK((o.exit == 1 || o.exit == 2));
    CHECK(has_code(o.err));
    CHECK_FALSE(has_non_finite(o.out));
  }
  const Outcome ok = sinew("run '" + model.string() + "' --set len=30mm --format json");
  INFO(ok.err);
  CHECK(ok.exit == 0);
  CHECK_FALSE(has_non_finite(ok.out));
}

TEST_CASE("sinew run on a pull with no equilibrium is exit 3 with a diagnostic", "[hostile][cli]") {
  const fs::path model = write("runaway.sinew",
                               "C = JOINT 0 0 0 1\n"
                               "M = JOINT 0 -50 0 1 /GROUNDED\n"
                               "CM = MUSCLE C M 40 1e9 0.5 law=force_source(10 N)\n");
  for (const std::string solver : {"newton", "relax"}) {
    const Outcome o = sinew("run '" + model.string() + "' --solver " + solver + " --format json");
    INFO(solver << ": exit " << o.exit << "\n" << o.err << o.out);
    CHECK((o.exit == 3 || o.exit == 1));
    CHECK(has_code(o.err));
    CHECK_FALSE(has_non_finite(o.out));
  }
}

TEST_CASE("sinew run with extreme moduli never prints a NaN", "[hostile][cli]") {
  for (const std::string k : {"1e30", "1e-30"}) {
    const fs::path model = write("modulus.sinew",
                                 "A = JOINT -30 0 0 1 /GROUNDED\n"
                                 "B = JOINT 30 0 0 1 /GROUNDED\n"
                                 "C = JOINT 0 -40 0 1\n"
                                 "M = JOINT 0 -100 0 1 /GROUNDED\n"
                                 "AC = TENDON A C 49.9 " +
                                     k +
                                     " 0.5\n"
                                     "BC = TENDON B C 49.9 " +
                                     k +
                                     " 0.5\n"
                                     "CM = MUSCLE C M 55 1e9 0.5\n");
    const Outcome o = sinew("run '" + model.string() + "' --format json");
    INFO("K = " << k << ": exit " << o.exit << "\n" << o.err << o.out);
    CHECK(o.exit < 128);
    CHECK((o.exit == 0 || has_code(o.err)));
    CHECK_FALSE(has_non_finite(o.out));
  }
}
