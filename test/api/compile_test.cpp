#include <catch2/catch.hpp>
#include <cstdio>

#include "sinew/sinew.hpp"
#include "test/api/junction.hpp"

TEST_CASE("api: compile a string and solve it to the closed form") {
  sinew::Compilation c = sinew::compile_string(kJunction, "junction.sinew");
  REQUIRE(c);
  CHECK(c.diagnostics.error_count() == 0);
  CHECK(c.model->cases() == std::vector<std::string>{"pull"});
  sinew::Result r = c.model->solve();
  REQUIRE(r.converged);
  CHECK(r.case_name == "pull");
  CHECK(r.report.checked);
  CHECK(r.report.status == "converged");
  CHECK(r.tension("CS") == Approx(11.08).margin(0.02));
  CHECK(r.tension("LR") == Approx(9.97).margin(0.02));
  CHECK(r.tension("LU") == Approx(r.tension("LR")).epsilon(1e-9));
  CHECK(r.tension("EC") == Approx(30).epsilon(1e-12));
  // Equilibrium of the junction from the returned values: the reactions balance the muscle.
  const sinew::NodeResult& o = r.node("O");
  REQUIRE(o.reaction);
  CHECK(o.reaction->at(0) == Approx(-30).margin(1e-6));
  CHECK_THROWS_AS(r.tension("XX"), sinew::Error);
}

TEST_CASE("api: params and variants override the source, with units") {
  sinew::CompileOptions options;
  options.params["E_slip"] = "2GPa";
  sinew::Compilation c = sinew::compile_string(kJunction, "junction.sinew", options);
  REQUIRE(c);
  sinew::Result r = c.model->solve();
  REQUIRE(r.converged);
  CHECK(r.tension("CS") > 11.08 + 1);  // the stiffer slip takes more
  bool found = false;
  for (const sinew::ParamInfo& p : c.model->params())
    if (p.name == "E_slip") found = p.value == Approx(2000);  // N/mm^2
  CHECK(found);

  options.params["E_slip"] = "2mm";  // wrong dimension: a diagnostic, not an exception
  sinew::Compilation bad = sinew::compile_string(kJunction, "junction.sinew", options);
  CHECK_FALSE(bad);
  REQUIRE(bad.diagnostics.error_count() >= 1);
}

TEST_CASE("api: a mistake is a diagnostic value with code, place and rendering") {
  const std::string text = "A = JOINT 0 0 0 1 /GROUNDED\nT = TENDON A B 10 1e9 0.5\n";
  sinew::Compilation c = sinew::compile_string(text, "bad.sinew");
  REQUIRE_FALSE(c);
  REQUIRE(c.diagnostics.has_errors());
  const sinew::Diagnostic& d = c.diagnostics.all().front();
  CHECK(d.code.size() == 5);
  CHECK(d.code[0] == 'E');
  CHECK(d.level == sinew::Level::error);
  REQUIRE(d.location);
  CHECK(d.location->file == "bad.sinew");
  CHECK(d.location->line == 2);
  CHECK(d.location->column == 14);  // the `B`
  CHECK(d.location->length == 1);
  CHECK(d.message.find('B') != std::string::npos);
  const std::string shown = c.diagnostics.text();
  CHECK(shown.find("bad.sinew:2:14") != std::string::npos);
  CHECK(shown.find('^') != std::string::npos);
  CHECK(c.diagnostics.json().find(d.code) != std::string::npos);
  CHECK(c.diagnostics.sarif().find("\"version\": \"2.1.0\"") != std::string::npos);
}

TEST_CASE("api: a did-you-mean carries its machine-applicable fix") {
  const std::string text =
      "A = JOINT 0 0 0 1 /GROUNDED\nBODY = JOINT 10 0 0 1\nT = TENDON A BODX 10 1e9 0.5\n";
  sinew::Compilation c = sinew::compile_string(text, "fix.sinew");
  REQUIRE_FALSE(c);
  const sinew::Diagnostic& d = c.diagnostics.all().front();
  REQUIRE(d.fixes.size() == 1);
  const sinew::DiagnosticFix& f = d.fixes.front();
  CHECK(f.replacement == "BODY");
  CHECK(f.message == "did you mean `BODY`?");
  CHECK(f.location.file == "fix.sinew");
  CHECK(f.location.line == 3);
  CHECK(f.location.column == 14);
  CHECK(f.location.length == 4);
  // Applied, the model compiles.
  std::string fixed = text;
  fixed.replace(text.find("BODX"), 4, f.replacement);
  CHECK(sinew::compile_string(fixed, "fix.sinew"));
}

TEST_CASE("api: a missing file is a diagnostic without a location") {
  sinew::Compilation c = sinew::compile_file("/nonexistent/model.sinew");
  REQUIRE_FALSE(c);
  REQUIRE(c.diagnostics.all().size() == 1);
  CHECK_FALSE(c.diagnostics.all()[0].location);
}

TEST_CASE("api: compile a file, lint on request") {
  sinew::CompileOptions options;
  options.lint = true;
  sinew::Compilation c =
      sinew::compile_file(SINEW_SOURCE_DIR "/studies/extensor/finger.sinew", options);
  REQUIRE(c);
  CHECK(c.model->nodes().size() > 20);
  CHECK(c.model->variants().count("topology") == 1);
  std::vector<sinew::Result> all = c.model->solve_all();
  REQUIRE(all.size() == c.model->cases().size());
  for (const sinew::Result& r : all) CHECK(r.converged);
}

TEST_CASE("api: solve options are checked, unknown cases named") {
  sinew::Compilation c = sinew::compile_string(kJunction, "junction.sinew");
  REQUIRE(c);
  sinew::SolveOptions options;
  options.case_name = "pul";
  try {
    (void)c.model->solve(options);
    FAIL("no exception");
  } catch (const sinew::Error& e) {
    CHECK(std::string(e.what()).find("did you mean `pull`") != std::string::npos);
  }
  options.case_name = "";
  options.solver = "gauss";
  CHECK_THROWS_AS(c.model->solve(options), sinew::Error);
  options.solver = "relax";
  sinew::Result relaxed = c.model->solve(options);
  REQUIRE(relaxed.converged);
  sinew::Result newton = c.model->solve();
  CHECK(relaxed.tension("CS") == Approx(newton.tension("CS")).margin(0.3));
}

TEST_CASE("api: a string imports the stdlib") {
  const std::string text =
      "import materials\nA = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\n"
      "T = TENDON A B 9 mm string_E string_r\ncase c { load B (2, 0, 0) N }\n";
  sinew::Compilation c = sinew::compile_string(text, "imports.sinew");
  INFO(c.diagnostics.text());
  REQUIRE(c);
  sinew::Result r = c.model->solve();
  REQUIRE(r.converged);
  CHECK(r.tension("T") == Approx(2).epsilon(1e-9));
}

TEST_CASE("api: moment arms and joint torques of a hinge (test/golden/cli/moment_arms.sinew)") {
  // An extensor over a pulley of radius 5 mm (r = -5 mm), a straight flexor (r = 13.574 mm).
  const char* text = R"(B = JOINT -40 0 0 1 /GROUNDED
J = JOINT 0 0 0 5 /HINGE axis=(0, 0, 1)
T = JOINT 20 -34.641016 0 1 /GROUNDED
P = BONE B J 40 8e9 4
D = BONE J T 40 8e9 4
Y = CYLINDER (0, 0, 0) (0, 0, 1) 5
OE = JOINT -5 5 0 0.5 /GROUNDED
X = JOINT 6.830127 -1.830127 0 0.5 /GROUNDED
O = JOINT -20 -8 0 0.5 /GROUNDED
I = JOINT bone=D t=0.5
EX = MUSCLE OE X 10 1e9 0.5 wrap=(over(Y, 0, -1)) law=force_source(20 N)
FL = MUSCLE O I 30 1e9 0.5 law=force_source(10 N)
case hold {
  mode forces
}
)";
  sinew::Compilation c = sinew::compile_string(text, "hinge.sinew");
  REQUIRE(c);
  sinew::Result r = c.model->solve();
  REQUIRE(r.converged);
  REQUIRE(r.moment_arms.size() == 2);
  CHECK(r.moment_arms[0].element == "EX");
  CHECK(r.moment_arms[0].joint == "J");
  CHECK(r.moment_arms[0].axis_name == "flexion");
  CHECK(r.moment_arms[0].axis[2] == Approx(-1));
  CHECK(r.moment_arms[0].moment_arm == Approx(-5).epsilon(1e-6));
  CHECK(r.moment_arms[1].moment_arm == Approx(13.5737).epsilon(1e-4));
  REQUIRE(r.joint_torques.size() == 1);
  CHECK(r.joint_torques[0].torque == Approx(20 * -5 + 10 * 13.5737).epsilon(1e-4));
  CHECK(r.joint_torques[0].torque + r.joint_torques[0].other == Approx(0).margin(1e-6));
}

namespace {
/// docs/api.md's loop over a Compilation's diagnostics, as the page writes it.
std::string print_all(const sinew::Compilation& c) {
  std::string out;
  char line[512];
  for (const sinew::Diagnostic& d : c.diagnostics.all()) {
    if (d.location)  // none for e.g. a missing file (E0001)
      std::snprintf(line, sizeof line, "%s %s:%d:%d %s\n", d.code.c_str(),
                    d.location->file.c_str(), d.location->line, d.location->column,
                    d.message.c_str());
    else
      std::snprintf(line, sizeof line, "%s %s\n", d.code.c_str(), d.message.c_str());
    out += line;
  }
  return out;
}
}  // namespace

TEST_CASE("api: docs/api.md's diagnostics loop prints one without a location") {
  const std::string missing = print_all(sinew::compile_file("/nonexistent/model.sinew"));
  CHECK(missing.rfind("E0001 ", 0) == 0);
  const std::string bad = print_all(
      sinew::compile_string("A = JOINT 0 0 0 1 /GROUNDED\nT = TENDON A B 10 1e9 0.5\n", "bad.sinew"));
  CHECK(bad.find("bad.sinew:2:14 unknown joint `B`") != std::string::npos);
}

TEST_CASE("api: every diagnostic string is UTF-8 whatever the source's bytes") {
  auto utf8 = [](const std::string& s) {
    for (size_t i = 0; i < s.size();) {
      const auto c = static_cast<unsigned char>(s[i]);
      const size_t n = c < 0x80 ? 1 : c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3
                                                             : c >= 0xF0 && c <= 0xF4   ? 4
                                                                                        : 0;
      if (n == 0 || i + n > s.size()) return false;
      for (size_t k = 1; k < n; ++k)
        if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
      i += n;
    }
    return true;
  };
  sinew::Compilation c = sinew::compile_string("A = JOINT 1 0 0 1 % caf\xE9\n", "latin1.sinew");
  REQUIRE_FALSE(c);
  const sinew::Diagnostic& d = c.diagnostics.all().front();
  CHECK(d.code == "E0101");
  CHECK(d.location->column == 24);
  CHECK(utf8(d.message));
  CHECK(utf8(d.label));
  CHECK(utf8(c.diagnostics.text()));
  CHECK(c.diagnostics.text().find("caf\xEF\xBF\xBD") != std::string::npos);
  CHECK(utf8(c.diagnostics.json()));
}
