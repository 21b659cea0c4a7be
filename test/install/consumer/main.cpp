// Compiles a model from a string through the installed libsinew.so and prints a tension: the
// tutorial's V-cable, whose `import materials` reads the installed stdlib.
#include <cstdio>
#include <sinew/sinew.hpp>

int main() {
  const char* text = R"(import materials
A = JOINT (-30, 0, 0) mm 1 mm /GROUNDED
B = JOINT (30, 0, 0) mm 1 mm /GROUNDED
C = JOINT (0, -40, 0) mm 1 mm
AC = TENDON A C 49.9 mm string_E string_r
BC = TENDON B C 49.9 mm string_E string_r
case hang { load C (0, -10, 0) N }
)";
  const sinew::Compilation compiled = sinew::compile_string(text, "v.sinew");
  if (!compiled) {
    std::fputs(compiled.diagnostics.text().c_str(), stderr);
    return 1;
  }
  const sinew::Result result = compiled.model->solve();
  std::printf("sinew %s\nAC %.3f N\n", sinew::version().c_str(), result.tension("AC"));
  return result.converged ? 0 : 1;
}
