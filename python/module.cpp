// The Python module's compiled half, `sinew._sinew`: pybind11 bindings of the public C++ API
// (include/sinew/sinew.hpp, libsinew.so) and nothing else. The Python half (sinew/__init__.py)
// adds compile(), CompileError, the Diagnostics list and Builder.build().
//
// The GIL is released while compiling, setting up a solver and solving. A Solver and a
// Builder are used by one thread at a time in C++; here each carries a mutex, taken after the
// GIL is released (never while holding it), so sharing one between Python threads serialises
// them instead of racing.
//
// Units everywhere: lengths mm, forces N, moduli N/mm^2 (MPa), angles rad.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sinew/sinew.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

// ---- small conversions --------------------------------------------------------------------

const char* level_name(sinew::Level level) {
  switch (level) {
    case sinew::Level::note:
      return "note";
    case sinew::Level::help:
      return "help";
    case sinew::Level::warning:
      return "warning";
    case sinew::Level::error:
      return "error";
  }
  return "error";
}

py::tuple vec(const sinew::Vec3& v) { return py::make_tuple(v[0], v[1], v[2]); }

/// A C++ string as a Python str that never fails to decode: a byte that is not UTF-8 becomes
/// U+FFFD (as in the JSON rendering). Every string of a diagnostic goes through it (the C++
/// API already gives UTF-8; this is the second guard, so a str() or repr() cannot raise).
py::str utf8(const std::string& s) {
  PyObject* o = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace");
  if (!o) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(o);
}

std::string type_name(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

/// A number from Python, for `what` ("forces `EC`"): a bool or a value that is not a number
/// is a TypeError (as for a param); an int too large for a double is sinew.Error, as an
/// infinite float is (the C++ API checks finiteness where it takes the value).
double number(const py::handle& value, const std::string& what) {
  if (py::isinstance<py::bool_>(value))
    throw py::type_error(what + ": a bool is not a number (give a number)");
  if (py::isinstance<py::str>(value) || !PyNumber_Check(value.ptr()))
    throw py::type_error(what + ": expected a number, got " + type_name(value) + " " +
                         std::string(py::repr(value)));
  const double x = PyFloat_AsDouble(value.ptr());
  if (x == -1.0 && PyErr_Occurred()) {
    if (!PyErr_ExceptionMatches(PyExc_OverflowError)) throw py::error_already_set();
    PyErr_Clear();
    throw sinew::Error(what + " must be finite (the int is too large for a float)");
  }
  return x;
}

/// (x, y, z) from Python: three numbers as number() reads them, else a TypeError.
sinew::Vec3 vector3(const py::handle& value, const std::string& what) {
  if (py::isinstance<py::str>(value) || !PySequence_Check(value.ptr()) ||
      PySequence_Size(value.ptr()) != 3) {
    PyErr_Clear();
    throw py::type_error(what + ": expected (x, y, z), three numbers, got " +
                         std::string(py::repr(value)));
  }
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
  sinew::Vec3 v{};
  for (size_t k = 0; k < 3; ++k) v[k] = number(seq[k], what);
  return v;
}

/// A param or variant value as the compiler reads it: a str as written ("40mm", "2 GPa"), a
/// number as its shortest round-trip text (read in the unit the param is written in).
std::string value_text(const py::handle& value, const std::string& what) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::bool_>(value))
    throw py::type_error(what + ": a bool is not a value (give a number or a str)");
  if (PyNumber_Check(value.ptr()) && !py::isinstance<py::str>(value)) {
    const double x = number(value, what);  // an int too large for a double: sinew.Error
    if (!std::isfinite(x)) throw sinew::Error(what + " must be finite");
    if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
    return py::repr(py::float_(x)).cast<std::string>();
  }
  throw py::type_error(what + ": expected a str such as \"40mm\" or a number, got " +
                       py::str(py::type::handle_of(value)).cast<std::string>());
}

std::map<std::string, std::string> text_map(const py::object& values, const char* what) {
  std::map<std::string, std::string> out;
  if (values.is_none()) return out;
  for (const auto& [key, value] : values.cast<py::dict>()) {
    const std::string name = py::str(key).cast<std::string>();
    out[name] = value_text(value, std::string(what) + " `" + name + "`");
  }
  return out;
}

std::vector<std::string> string_list(const py::object& values) {
  std::vector<std::string> out;
  if (values.is_none()) return out;
  if (py::isinstance<py::str>(values)) return {values.cast<std::string>()};
  for (const py::handle& v : values) out.push_back(py::str(v).cast<std::string>());
  return out;
}

sinew::CompileOptions compile_options(const py::object& params, const py::object& variants,
                                      const py::object& import_paths, const py::object& warnings,
                                      bool lint, size_t expansion_limit = 10'000'000,
                                      size_t memory_limit_mib = 512) {
  sinew::CompileOptions options;
  if (expansion_limit == 0 || memory_limit_mib == 0)
    throw py::value_error("expansion_limit and memory_limit_mib must be positive");
  options.expansion_limit = expansion_limit;
  options.memory_limit_mib = memory_limit_mib;
  options.params = text_map(params, "param");
  options.variants = text_map(variants, "variant");
  if (!import_paths.is_none())
    for (const py::handle& p : import_paths)
      options.import_paths.push_back(py::str(py::module_::import("os").attr("fspath")(p)));
  options.warnings = string_list(warnings);
  options.lint = lint;
  return options;
}

sinew::SolveOptions solve_options(const py::object& case_name, const std::string& solver,
                                  double tolerance, double threshold, int max_iterations,
                                  bool joint_mechanics, bool warm_start = true) {
  sinew::SolveOptions options;
  if (!case_name.is_none()) options.case_name = py::str(case_name).cast<std::string>();
  options.solver = solver;
  options.tolerance = tolerance;
  options.threshold = threshold;
  options.max_iterations = max_iterations;
  options.warm_start = warm_start;
  options.joint_mechanics = joint_mechanics;
  return options;
}

/// The Python list subclass sinew.Diagnostics (sinew/__init__.py) around C++ diagnostics.
py::object python_diagnostics(const sinew::Diagnostics& diagnostics) {
  return py::module_::import("sinew").attr("Diagnostics")(py::cast(diagnostics));
}

py::array_t<double> read_only(py::array_t<double> a) {
  a.attr("setflags")("write"_a = false);
  return a;
}

// ---- the wrapped objects ------------------------------------------------------------------

struct PyModel {
  std::shared_ptr<const sinew::Model> model;
};

/// One solved case; the Python views (dicts, numpy arrays, diagnostics) are made on first use.
struct PyResult {
  sinew::Result r;
  py::object tensions, positions, reactions, contacts, lengths, rest_lengths, slack, node_names,
      element_names, diagnostics;

  py::object get_tensions() {
    if (!tensions) {
      py::dict d;
      for (const sinew::ElementResult& e : r.elements) d[py::str(e.name)] = e.tension;
      tensions = std::move(d);
    }
    return tensions;
  }
  template <class F>
  static py::object node_matrix(const sinew::Result& r, F&& value) {
    py::array_t<double> a({static_cast<py::ssize_t>(r.nodes.size()), py::ssize_t{3}});
    auto m = a.mutable_unchecked<2>();
    for (size_t i = 0; i < r.nodes.size(); ++i) {
      const std::optional<sinew::Vec3> v = value(r.nodes[i]);
      for (py::ssize_t k = 0; k < 3; ++k)
        m(static_cast<py::ssize_t>(i), k) =
            v ? (*v)[static_cast<size_t>(k)] : std::numeric_limits<double>::quiet_NaN();
    }
    return read_only(std::move(a));
  }
  template <class T, class F>
  static py::object element_vector(const sinew::Result& r, F&& value) {
    py::array_t<T> a(static_cast<py::ssize_t>(r.elements.size()));
    auto v = a.template mutable_unchecked<1>();
    for (size_t e = 0; e < r.elements.size(); ++e)
      v(static_cast<py::ssize_t>(e)) = value(r.elements[e]);
    a.attr("setflags")("write"_a = false);
    return a;
  }
};

std::map<std::string, sinew::ParamInfo> params_by_name(const sinew::Model& m) {
  std::map<std::string, sinew::ParamInfo> out;
  for (const sinew::ParamInfo& p : m.params()) out.emplace(p.name, p);
  return out;
}

/// A kept sinew::Solver, with the params it was given (set_param) so that they can be undone.
/// Everything here is plain C++: it is used with the GIL released, under `mutex`.
struct PySolver {
  std::shared_ptr<const sinew::Model> model;
  sinew::Solver solver;
  std::map<std::string, sinew::ParamInfo> compiled;  ///< the model's params as compiled
  std::map<std::string, std::string> params;         ///< set_param values in effect
  std::mutex mutex;

  PySolver(std::shared_ptr<const sinew::Model> m, const sinew::SolveOptions& options)
      : model(m), solver(m, options), compiled(params_by_name(*m)) {}
};

struct PyBuilder {
  sinew::Builder builder;
  std::mutex mutex;
};

/// The text that sets param `p` back to its compiled value exactly: the value in its
/// dimension's internal unit (ParamInfo::value), which is 1:1 (no rounding). A unit of the
/// language (frontend/units.cpp) maps to the internal unit of its dimension; any other unit
/// is already the internal one, a product such as "N*mm^2" (frontend internal_unit()),
/// written back as `value * (1 N) * (1 mm)^2`.
std::string compiled_text(const sinew::ParamInfo& p) {
  static const std::map<std::string, std::string> internal{
      {"", ""},         {"mm", "mm"},     {"cm", "mm"},      {"m", "mm"},
      {"N", "N"},       {"kN", "N"},      {"Pa", "MPa"},     {"kPa", "MPa"},
      {"MPa", "MPa"},   {"GPa", "MPa"},   {"N/mm^2", "MPa"}, {"N/mm\xC2\xB2", "MPa"},
      {"N/mm2", "MPa"}, {"N/mm", "N/mm"}, {"deg", "rad"},    {"rad", "rad"}};
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, p.value);  // round-trip
  std::string text(buffer, ec == std::errc() ? end : buffer);
  if (auto it = internal.find(p.unit); it != internal.end()) {
    if (!it->second.empty()) text += " " + it->second;
    return text;
  }
  size_t begin = 0;
  while (begin <= p.unit.size()) {
    size_t star = p.unit.find('*', begin);
    if (star == std::string::npos) star = p.unit.size();
    const std::string part = p.unit.substr(begin, star - begin);
    const size_t caret = part.find('^');
    text += " * (1 " + part.substr(0, caret) + ")";
    if (caret != std::string::npos) text += "^(" + part.substr(caret + 1) + ")";
    begin = star + 1;
  }
  return text;
}

/// Every change one solve() call makes, converted from Python while the GIL is held.
struct Changes {
  std::vector<std::pair<std::string, sinew::Vec3>> loads, positions;
  std::vector<std::pair<std::string, double>> forces, lengths, activations, rest_lengths, moduli;
  std::map<std::string, std::string> params;

  /// {name: value} with each value read by number() or vector3() (a bool is a TypeError).
  template <class T>
  static std::vector<std::pair<std::string, T>> items(const py::object& d, const char* what) {
    std::vector<std::pair<std::string, T>> out;
    if (d.is_none()) return out;
    if (!py::isinstance<py::dict>(d))
      throw py::type_error(std::string(what) + ": expected a dict name -> value");
    for (const auto& [key, value] : d.cast<py::dict>()) {
      const std::string name = py::str(key).cast<std::string>();
      const std::string where = std::string(what) + " `" + name + "`";
      if constexpr (std::is_same_v<T, sinew::Vec3>)
        out.emplace_back(name, vector3(value, where));
      else
        out.emplace_back(name, number(value, where));
    }
    return out;
  }
};

/// Applies `c` to the solver (the caller holds its mutex, not the GIL). `fresh`: start from
/// the compiled case's values, undoing earlier changes and params.
void apply(PySolver& s, const Changes& c, bool fresh) {
  if (fresh) {
    s.solver.reset();
    // Params set before and not now go back to their compiled values.
    for (auto it = s.params.begin(); it != s.params.end();) {
      if (c.params.count(it->first)) {
        ++it;
        continue;
      }
      s.solver.set_param(it->first, compiled_text(s.compiled.at(it->first)));
      it = s.params.erase(it);
    }
  }
  for (const auto& [name, text] : c.params) {
    auto it = s.params.find(name);
    if (it != s.params.end() && it->second == text) continue;  // already in effect
    s.solver.set_param(name, text);
    s.params[name] = text;
  }
  for (const auto& [n, v] : c.loads) s.solver.set_load(n, v);
  for (const auto& [n, v] : c.positions) s.solver.set_position(n, v);
  for (const auto& [n, v] : c.forces) s.solver.set_force(n, v);
  for (const auto& [n, v] : c.lengths) s.solver.set_length(n, v);
  for (const auto& [n, v] : c.activations) s.solver.set_activation(n, v);
  for (const auto& [n, v] : c.rest_lengths) s.solver.set_rest_length(n, v);
  for (const auto& [n, v] : c.moduli) s.solver.set_modulus(n, v);
}

py::object wrap_compilation(sinew::Compilation c) {
  py::object model = py::none();
  if (c.model) model = py::cast(PyModel{std::move(c.model)});
  return py::make_tuple(model, python_diagnostics(c.diagnostics));
}

py::object wrap_result(sinew::Result r) {
  auto out = std::make_unique<PyResult>();
  out->r = std::move(r);
  return py::cast(std::move(out));
}

template <class Fn>
void with_builder(PyBuilder& b, Fn&& fn) {
  py::gil_scoped_release nogil;
  std::lock_guard lock(b.mutex);
  fn(b.builder);
}

}  // namespace

PYBIND11_MODULE(_sinew, m) {
  m.doc() =
      "sinew's compiled core: bindings of the public C++ API (libsinew.so). Use the package "
      "`sinew`, not this module. Units: mm, N, N/mm^2 (MPa), rad.";
  m.attr("__version__") = sinew::version();
  m.def("version", &sinew::version, "The library's version, e.g. \"0.1.0\".");

  // sinew::Error -> sinew.Error (a ValueError): a caller's mistake in using the API.
  static py::exception<sinew::Error>& error_type =
      py::register_exception<sinew::Error>(m, "Error", PyExc_ValueError);
  // Tried before pybind's own translator: the message may quote a name, and must never fail
  // to decode (utf8()).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sinew::Error& e) {
      PyErr_SetObject(error_type.ptr(), utf8(e.what()).ptr());
    }
  });
  m.attr("Error").attr("__doc__") =
      "A mistake in using the API (a ValueError): an unknown node, element, case or solver "
      "name (the message names it, with a \"did you mean\"), a wrong kind of element for a "
      "setting, a non-finite value. Never raised for a mistake in a model's source (that is "
      "sinew.CompileError).";

  // ---- diagnostics ----------------------------------------------------------------------
  py::class_<sinew::DiagnosticNote>(m, "Note",
                                    "A note or help line of a diagnostic (\"did you mean ...\").")
      .def_property_readonly(
          "level", [](const sinew::DiagnosticNote& n) { return level_name(n.level); },
          "\"note\" or \"help\".")
      .def_property_readonly(
          "message", [](const sinew::DiagnosticNote& n) { return utf8(n.message); },
          "The note's text.")
      .def_property_readonly(
          "file",
          [](const sinew::DiagnosticNote& n) -> py::object {
            return n.location ? py::object(utf8(n.location->file)) : py::object(py::none());
          },
          "The file it points into, or None.")
      .def_property_readonly(
          "line",
          [](const sinew::DiagnosticNote& n) -> py::object {
            return n.location ? py::int_(n.location->line) : py::object(py::none());
          },
          "1-based line, or None.")
      .def_property_readonly(
          "column",
          [](const sinew::DiagnosticNote& n) -> py::object {
            return n.location ? py::int_(n.location->column) : py::object(py::none());
          },
          "1-based column (code points), or None.")
      .def("__repr__", [](const sinew::DiagnosticNote& n) {
        return utf8("<sinew.Note " + std::string(level_name(n.level)) + ": " + n.message + ">");
      });

  py::class_<sinew::DiagnosticFix>(
      m, "Fix",
      "A machine-applicable edit: replace `length` code points at (file, line, column) by "
      "`replacement`. Its message is also one of the diagnostic's help notes.")
      .def_property_readonly(
          "message", [](const sinew::DiagnosticFix& f) { return utf8(f.message); },
          "e.g. \"did you mean `EC`?\"")
      .def_property_readonly(
          "replacement", [](const sinew::DiagnosticFix& f) { return utf8(f.replacement); },
          "The text to put there.")
      .def_property_readonly(
          "file", [](const sinew::DiagnosticFix& f) { return utf8(f.location.file); },
          "The file to edit.")
      .def_property_readonly(
          "line", [](const sinew::DiagnosticFix& f) { return f.location.line; }, "1-based line.")
      .def_property_readonly(
          "column", [](const sinew::DiagnosticFix& f) { return f.location.column; },
          "1-based column in code points.")
      .def_property_readonly(
          "length", [](const sinew::DiagnosticFix& f) { return f.location.length; },
          "How many code points to replace.")
      .def("__repr__",
           [](const sinew::DiagnosticFix& f) { return utf8("<sinew.Fix " + f.message + ">"); });

  py::class_<sinew::Diagnostic>(
      m, "Diagnostic",
      "One diagnostic: code (\"E0201\"), name (\"unknown-joint\"), level, message, the primary "
      "place (file, 1-based line and column in code points, length in code points; None when it "
      "has none, e.g. a missing file), its label and notes.")
      .def_property_readonly(
          "code", [](const sinew::Diagnostic& d) { return utf8(d.code); },
          "Stable code, e.g. \"E0201\".")
      .def_property_readonly(
          "name", [](const sinew::Diagnostic& d) { return utf8(d.name); },
          "kebab-case name, e.g. \"unknown-joint\".")
      .def_property_readonly(
          "level", [](const sinew::Diagnostic& d) { return level_name(d.level); },
          "\"error\", \"warning\", \"note\" or \"help\".")
      .def_property_readonly(
          "message", [](const sinew::Diagnostic& d) { return utf8(d.message); },
          "The diagnostic's text.")
      .def_property_readonly(
          "label", [](const sinew::Diagnostic& d) { return utf8(d.label); },
          "The primary span's label.")
      .def_property_readonly(
          "file",
          [](const sinew::Diagnostic& d) -> py::object {
            return d.location ? py::object(utf8(d.location->file)) : py::object(py::none());
          },
          "The file name diagnostics show, or None.")
      .def_property_readonly(
          "line",
          [](const sinew::Diagnostic& d) -> py::object {
            return d.location ? py::int_(d.location->line) : py::object(py::none());
          },
          "1-based line, or None.")
      .def_property_readonly(
          "column",
          [](const sinew::Diagnostic& d) -> py::object {
            return d.location ? py::int_(d.location->column) : py::object(py::none());
          },
          "1-based column in code points, or None.")
      .def_property_readonly(
          "length",
          [](const sinew::Diagnostic& d) -> py::object {
            return d.location ? py::int_(d.location->length) : py::object(py::none());
          },
          "The primary span's length in code points, or None.")
      .def_readonly("notes", &sinew::Diagnostic::notes, "list of Note.")
      .def_readonly("fixes", &sinew::Diagnostic::fixes, "list of Fix (machine-applicable edits).")
      .def("__repr__", [](const sinew::Diagnostic& d) {
        std::string where;
        if (d.location)
          where = " at " + d.location->file + ":" + std::to_string(d.location->line) + ":" +
                  std::to_string(d.location->column);
        return utf8("<sinew.Diagnostic " + d.code + " " + level_name(d.level) + where + ": " +
                    d.message + ">");
      });

  py::class_<sinew::Diagnostics>(m, "_Diagnostics",
                                 "The C++ diagnostics with their renderers (see "
                                 "sinew.Diagnostics, the list users see).")
      .def("all", &sinew::Diagnostics::all)
      .def_property_readonly("error_count", &sinew::Diagnostics::error_count)
      .def_property_readonly("warning_count", &sinew::Diagnostics::warning_count)
      .def(
          "text", [](const sinew::Diagnostics& d, bool color) { return utf8(d.text(color)); },
          "color"_a = false)
      .def("json", [](const sinew::Diagnostics& d) { return utf8(d.json()); })
      .def("sarif", [](const sinew::Diagnostics& d) { return utf8(d.sarif()); });

  // ---- compiling ------------------------------------------------------------------------
  m.def(
      "compile_file",
      [](const std::string& path, const py::object& params, const py::object& variants,
         const py::object& import_paths, const py::object& warnings, bool lint,
         size_t expansion_limit, size_t memory_limit_mib) {
        sinew::CompileOptions options = compile_options(params, variants, import_paths, warnings,
                                                        lint, expansion_limit, memory_limit_mib);
        sinew::Compilation c;
        {
          py::gil_scoped_release nogil;
          c = sinew::compile_file(path, options);
        }
        return wrap_compilation(std::move(c));
      },
      "path"_a, "params"_a = py::none(), "variants"_a = py::none(), "import_paths"_a = py::none(),
      "warnings"_a = py::none(), "lint"_a = false, "expansion_limit"_a = 10'000'000,
      "memory_limit_mib"_a = 512,
      "Compiles a file: (Model or None, Diagnostics). Use sinew.compile().");
  m.def(
      "compile_string",
      [](const std::string& text, const std::string& name, const py::object& params,
         const py::object& variants, const py::object& import_paths, const py::object& warnings,
         bool lint, size_t expansion_limit, size_t memory_limit_mib) {
        sinew::CompileOptions options = compile_options(params, variants, import_paths, warnings,
                                                        lint, expansion_limit, memory_limit_mib);
        sinew::Compilation c;
        {
          py::gil_scoped_release nogil;
          c = sinew::compile_string(text, name, options);
        }
        return wrap_compilation(std::move(c));
      },
      "text"_a, "name"_a = "<string>", "params"_a = py::none(), "variants"_a = py::none(),
      "import_paths"_a = py::none(), "warnings"_a = py::none(), "lint"_a = false,
      "expansion_limit"_a = 10'000'000, "memory_limit_mib"_a = 512,
      "Compiles source text: (Model or None, Diagnostics). Use sinew.compile().");

  // ---- results --------------------------------------------------------------------------
  py::class_<sinew::Attempt>(m, "Attempt", "One strategy newton tried for a solve.")
      .def_readonly("strategy", &sinew::Attempt::strategy,
                    "\"newton\", \"stiff-limit\", \"continuation\" or \"relax+newton\".")
      .def_readonly("status", &sinew::Attempt::status, "As SolveReport.status.")
      .def_readonly("iterations", &sinew::Attempt::iterations, "Newton iterations of this attempt.")
      .def_readonly("residual", &sinew::Attempt::residual, "N.")
      .def_readonly("detail", &sinew::Attempt::detail, "Why it stopped.")
      .def("__repr__", [](const sinew::Attempt& a) {
        return "<sinew.Attempt " + a.strategy + " " + a.status + " after " +
               std::to_string(a.iterations) + " iterations>";
      });

  py::class_<sinew::SolveReport>(m, "SolveReport", "How a solve went.")
      .def_readonly("status", &sinew::SolveReport::status,
                    "converged, max_iterations, diverged, mechanism, non_finite, unverified or unstable.")
      .def_readonly("solver", &sinew::SolveReport::solver, "\"newton\" or \"relax\".")
      .def_readonly("strategy", &sinew::SolveReport::strategy,
                    "newton: the strategy that produced the result.")
      .def_readonly("iterations", &sinew::SolveReport::iterations,
                    "Iterations of the strategy that produced the result.")
      .def_readonly("residual", &sinew::SolveReport::residual,
                    "N, the largest residual force on a free coordinate.")
      .def_readonly("checked_residual", &sinew::SolveReport::checked_residual,
                    "N, recomputed by the independent check.")
      .def_readonly("checked", &sinew::SolveReport::checked,
                    "True when the independent check passed.")
      .def_readonly("worst_node", &sinew::SolveReport::worst_node,
                    "Where the residual is largest (or the mechanism).")
      .def_readonly("detail", &sinew::SolveReport::detail,
                    "Why it stopped, when it did not converge.")
      .def_readonly("attempts", &sinew::SolveReport::attempts, "list of Attempt.")
      .def("__repr__", [](const sinew::SolveReport& r) {
        return "<sinew.SolveReport " + r.status + " " + r.solver + "/" + r.strategy + " " +
               std::to_string(r.iterations) + " iterations, residual " +
               py::repr(py::float_(r.residual)).cast<std::string>() + " N>";
      });

  py::class_<PyResult>(
      m, "Result",
      "One load case solved. Nodes and elements are in the model's order (node_names, "
      "element_names). Units: positions and lengths mm, forces N.")
      .def_property_readonly(
          "case", [](const PyResult& r) { return r.r.case_name; },
          "The case's name, or \"default\".")
      .def_property_readonly(
          "converged", [](const PyResult& r) { return r.r.converged; },
          "True when the solver converged and the result passed the check.")
      .def_property_readonly(
          "report", [](const PyResult& r) { return r.r.report; }, "The SolveReport.")
      .def_property_readonly("tensions", &PyResult::get_tensions,
                             "dict element name -> tension, N (positive in tension, negative "
                             "in compression).")
      .def(
          "tension", [](const PyResult& r, const std::string& name) { return r.r.tension(name); },
          "name"_a, "The tension of element `name`, N; sinew.Error for an unknown name.")
      .def_property_readonly(
          "positions",
          [](PyResult& r) {
            if (!r.positions)
              r.positions = PyResult::node_matrix(
                  r.r, [](const sinew::NodeResult& n) { return std::optional(n.position); });
            return r.positions;
          },
          "numpy float64 array (nodes x 3): node positions at equilibrium, mm (read-only).")
      .def_property_readonly(
          "reactions",
          [](PyResult& r) {
            if (!r.reactions)
              r.reactions =
                  PyResult::node_matrix(r.r, [](const sinew::NodeResult& n) { return n.reaction; });
            return r.reactions;
          },
          "numpy float64 array (nodes x 3): support forces, N; NaN rows for nodes without "
          "a support (free nodes).")
      .def_property_readonly(
          "contacts",
          [](PyResult& r) {
            if (!r.contacts)
              r.contacts =
                  PyResult::node_matrix(r.r, [](const sinew::NodeResult& n) { return n.contact; });
            return r.contacts;
          },
          "numpy float64 array (nodes x 3): forces surfaces apply to nodes, N; NaN rows for "
          "nodes without contact.")
      .def_property_readonly(
          "lengths",
          [](PyResult& r) {
            if (!r.lengths)
              r.lengths = PyResult::element_vector<double>(
                  r.r, [](const sinew::ElementResult& e) { return e.length; });
            return r.lengths;
          },
          "numpy float64 array (elements): current (wrapped) path lengths, mm.")
      .def_property_readonly(
          "rest_lengths",
          [](PyResult& r) {
            if (!r.rest_lengths)
              r.rest_lengths = PyResult::element_vector<double>(
                  r.r, [](const sinew::ElementResult& e) { return e.rest_length; });
            return r.rest_lengths;
          },
          "numpy float64 array (elements): rest lengths, mm.")
      .def_property_readonly(
          "slack",
          [](PyResult& r) {
            if (!r.slack)
              r.slack = PyResult::element_vector<bool>(
                  r.r, [](const sinew::ElementResult& e) { return e.slack; });
            return r.slack;
          },
          "numpy bool array (elements): True where a strand is slack.")
      .def_property_readonly(
          "node_names",
          [](PyResult& r) {
            if (!r.node_names) {
              py::list l;
              for (const sinew::NodeResult& n : r.r.nodes) l.append(n.name);
              r.node_names = std::move(l);
            }
            return r.node_names;
          },
          "list of node names: the rows of positions, reactions and contacts.")
      .def_property_readonly(
          "element_names",
          [](PyResult& r) {
            if (!r.element_names) {
              py::list l;
              for (const sinew::ElementResult& e : r.r.elements) l.append(e.name);
              r.element_names = std::move(l);
            }
            return r.element_names;
          },
          "list of element names: the keys of tensions, the entries of lengths.")
      .def_property_readonly(
          "element_kinds",
          [](const PyResult& r) {
            py::list l;
            for (const sinew::ElementResult& e : r.r.elements) l.append(e.kind);
            return l;
          },
          "list of element kinds (bone, muscle, tendon, pulley, ligament).")
      .def_property_readonly(
          "moment_arms",
          [](const PyResult& r) {
            py::list l;
            for (const sinew::MomentArm& a : r.r.moment_arms) {
              py::dict d;
              d["element"] = a.element;
              d["joint"] = a.joint;
              d["axis_name"] = a.axis_name;
              d["axis"] = vec(a.axis);
              d["moment_arm_mm"] = a.moment_arm;
              l.append(d);
            }
            return l;
          },
          "list of dicts (element, joint, axis_name, axis, moment_arm_mm): the moment arm "
          "r = -dL/dtheta, mm, of every strand that crosses a joint, about each joint axis.")
      .def_property_readonly(
          "sensitivities",
          [](const PyResult& r) {
            py::list l;
            for (const sinew::Sensitivity& x : r.r.sensitivities) {
              py::dict d;
              d["output"] = x.output;
              d["parameter"] = x.parameter;
              d["unit"] = x.unit;
              d["derivative"] = x.derivative ? py::cast(*x.derivative) : py::none();
              d["elasticity"] = x.elasticity ? py::cast(*x.elasticity) : py::none();
              d["output_value"] = x.output_value;
              d["parameter_value"] = x.parameter_value;
              if (!x.reason.empty()) d["reason"] = x.reason;
              l.append(d);
            }
            return l;
          },
          "list of dicts (output, parameter, unit, derivative, elasticity, output_value, "
          "parameter_value[, reason]) after solve(sensitivities=True): d output / d parameter "
          "at the equilibrium (None where it does not exist, with the reason); empty "
          "otherwise (sensitivities_note says why when asked for).")
      .def_property_readonly(
          "sensitivities_note", [](const PyResult& r) { return r.r.sensitivities_note; },
          "why solve(sensitivities=True) gave no sensitivities ('' when it did).")
      .def_property_readonly(
          "joint_torques",
          [](const PyResult& r) {
            py::list l;
            for (const sinew::JointTorque& t : r.r.joint_torques) {
              py::dict d;
              d["joint"] = t.joint;
              d["axis_name"] = t.axis_name;
              d["axis"] = vec(t.axis);
              d["torque_Nmm"] = t.torque;
              d["other_torque_Nmm"] = t.other;
              l.append(d);
            }
            return l;
          },
          "list of dicts (joint, axis_name, axis, torque_Nmm, other_torque_Nmm): the sum of "
          "T r over the strands crossing each joint axis, N mm, and the moment of the rest.")
      .def_property_readonly(
          "diagnostics",
          [](PyResult& r) {
            if (!r.diagnostics) r.diagnostics = python_diagnostics(r.r.diagnostics);
            return r.diagnostics;
          },
          "sinew.Diagnostics of the solve: S7001 (not converged), S7004, S7010, ... pointing at "
          "the source.")
      .def("__repr__", [](const PyResult& r) {
        return "<sinew.Result case " + r.r.case_name + ": " + r.r.report.status + " (" +
               r.r.report.solver + "), " + std::to_string(r.r.elements.size()) + " elements>";
      });

  // ---- the model ------------------------------------------------------------------------
  py::class_<sinew::NodeInfo>(m, "NodeInfo", "A node of the compiled model.")
      .def_readonly("name", &sinew::NodeInfo::name, "The node's name.")
      .def_readonly("kind", &sinew::NodeInfo::kind, "free, grounded, hinge, slider, insertion.")
      .def_property_readonly(
          "position", [](const sinew::NodeInfo& n) { return vec(n.position); },
          "Start position (x, y, z), mm.")
      .def("__repr__", [](const sinew::NodeInfo& n) {
        return "<sinew.NodeInfo " + n.name + " (" + n.kind + ")>";
      });
  py::class_<sinew::ElementInfo>(m, "ElementInfo", "An element of the compiled model.")
      .def_readonly("name", &sinew::ElementInfo::name,
                    "The element's name (submodel instances prefixed: \"radial.LB\").")
      .def_readonly("kind", &sinew::ElementInfo::kind, "bone, muscle, tendon, pulley, ligament.")
      .def_readonly("law", &sinew::ElementInfo::law,
                    "linear, tension_linear, toe_linear, ..., force_source, hill.")
      .def_readonly("path", &sinew::ElementInfo::path, "list of node names.")
      .def_readonly("rest_length", &sinew::ElementInfo::rest_length, "mm.")
      .def_readonly("modulus", &sinew::ElementInfo::modulus, "N/mm^2.")
      .def_readonly("radius", &sinew::ElementInfo::radius, "mm.")
      .def("__repr__", [](const sinew::ElementInfo& e) {
        return "<sinew.ElementInfo " + e.name + " (" + e.kind + ", " + e.law + ")>";
      });
  py::class_<sinew::ParamInfo>(m, "Param", "A param of the compiled model.")
      .def_readonly("name", &sinew::ParamInfo::name, "The param's name.")
      .def_readonly("value", &sinew::ParamInfo::value,
                    "The value in internal units (mm, N, rad, N/mm^2).")
      .def_readonly("unit", &sinew::ParamInfo::unit,
                    "The unit the param is written in (\"mm\", \"GPa\", \"\" ...); a bare "
                    "number given for it is read in this unit.")
      .def("__float__", [](const sinew::ParamInfo& p) { return p.value; })
      .def("__repr__", [](const sinew::ParamInfo& p) {
        return "<sinew.Param " + p.name + " = " +
               py::repr(py::float_(p.value)).cast<std::string>() + " (internal units; written in " +
               (p.unit.empty() ? "no unit" : p.unit) + ")>";
      });

  py::class_<PyModel>(m, "Model",
                      "A compiled, verified model. Immutable: share it between threads freely "
                      "(each thread its own Solver).")
      .def_property_readonly(
          "nodes", [](const PyModel& p) { return p.model->nodes(); }, "list of NodeInfo.")
      .def_property_readonly(
          "elements", [](const PyModel& p) { return p.model->elements(); }, "list of ElementInfo.")
      .def_property_readonly(
          "node_names",
          [](const PyModel& p) {
            py::list l;
            for (const sinew::NodeInfo& n : p.model->nodes()) l.append(n.name);
            return l;
          },
          "list of node names, in the model's order.")
      .def_property_readonly(
          "element_names",
          [](const PyModel& p) {
            py::list l;
            for (const sinew::ElementInfo& e : p.model->elements()) l.append(e.name);
            return l;
          },
          "list of element names, in the model's order.")
      .def_property_readonly(
          "cases", [](const PyModel& p) { return p.model->cases(); },
          "list of case names (empty: the model is solved once, as \"default\").")
      .def_property_readonly(
          "params",
          [](const PyModel& p) {
            py::dict d;
            for (const sinew::ParamInfo& info : p.model->params()) d[py::str(info.name)] = info;
            return d;
          },
          "dict param name -> Param (value in internal units: mm, N, rad, N/mm^2; unit as "
          "written).")
      .def_property_readonly(
          "variants", [](const PyModel& p) { return p.model->variants(); },
          "dict variant name -> the chosen choice.")
      .def_property_readonly(
          "diagnostics",
          [](const PyModel& p) { return python_diagnostics(p.model->diagnostics()); },
          "sinew.Diagnostics: the warnings of the compile (and lint).")
      .def(
          "ir_text", [](const PyModel& p) { return p.model->ir_text(); },
          "The verified IR in its stable text form (`sinew ir`).")
      .def(
          "solve",
          [](const PyModel& p, const py::object& case_name, const std::string& solver,
             double tolerance, double threshold, int max_iterations, bool sensitivities,
             bool joint_mechanics) {
            sinew::SolveOptions options = solve_options(case_name, solver, tolerance, threshold,
                                                        max_iterations, joint_mechanics);
            options.sensitivities = sensitivities;
            sinew::Result r;
            {
              py::gil_scoped_release nogil;
              r = p.model->solve(options);
            }
            return wrap_result(std::move(r));
          },
          "case"_a = py::none(), "solver"_a = "newton", "tolerance"_a = 1e-9, "threshold"_a = 0.25,
          "max_iterations"_a = 0, "sensitivities"_a = false, "joint_mechanics"_a = true,
          "Solves one case (None: the first, or the model as written) and returns a Result.\n\n"
          "solver: \"newton\" or \"relax\"; tolerance: newton's stopping residual, N; "
          "threshold: relax's stopping residual, N; max_iterations: 0 for the solver's default "
          "cap; sensitivities: also Result.sensitivities (newton; each param costs two "
          "compiles); joint_mechanics: False leaves Result.moment_arms and joint_torques "
          "empty (cheaper repeated solves). sinew.Error for an unknown case or solver; a solver "
          "failure is a Result "
          "with converged False and an S7001 diagnostic. Releases the GIL.")
      .def(
          "solve_all",
          [](const PyModel& p, const std::string& solver, double tolerance, double threshold,
             int max_iterations, bool joint_mechanics) {
            const sinew::SolveOptions options = solve_options(
                py::none(), solver, tolerance, threshold, max_iterations, joint_mechanics);
            std::vector<sinew::Result> all;
            {
              py::gil_scoped_release nogil;
              all = p.model->solve_all(options);
            }
            py::list out;
            for (sinew::Result& r : all) out.append(wrap_result(std::move(r)));
            return out;
          },
          "solver"_a = "newton", "tolerance"_a = 1e-9, "threshold"_a = 0.25, "max_iterations"_a = 0,
          "joint_mechanics"_a = true,
          "Solves every case in order (the model as written when it has none): list of Result. "
          "Options as solve(). Releases the GIL.")
      .def(
          "solver",
          [](const PyModel& p, const py::object& case_name, const std::string& solver,
             double tolerance, double threshold, int max_iterations, bool warm_start,
             bool joint_mechanics) {
            const sinew::SolveOptions options =
                solve_options(case_name, solver, tolerance, threshold, max_iterations,
                              joint_mechanics, warm_start);
            py::gil_scoped_release nogil;
            return std::make_unique<PySolver>(p.model, options);
          },
          "case"_a = py::none(), "solver"_a = "newton", "tolerance"_a = 1e-9, "threshold"_a = 0.25,
          "max_iterations"_a = 0, "warm_start"_a = true, "joint_mechanics"_a = true,
          "A kept Solver for one case: set up once (packed model, pattern, ordering, symbolic "
          "factorisation), then solved again and again with changed inputs, each solve "
          "warm-started from the last equilibrium (warm_start=False: from the start geometry, "
          "still reusing the set-up). Options as solve(). Releases the GIL.")
      .def("__repr__", [](const PyModel& p) {
        return "<sinew.Model " + std::to_string(p.model->nodes().size()) + " nodes, " +
               std::to_string(p.model->elements().size()) + " elements, " +
               std::to_string(p.model->cases().size()) + " cases>";
      });

  // ---- the kept solver ------------------------------------------------------------------
  py::class_<PySolver>(
      m, "Solver",
      "A kept solver for one case of a model (Model.solver()). solve(...) takes the changes "
      "of one solve; by default each call starts from the compiled case's values plus exactly "
      "the changes given (keep=True: on top of the changes in effect). A Solver is used by one "
      "thread at a time (concurrent calls from several threads are serialised); give each "
      "thread its own. Units: mm, N, N/mm^2.")
      .def(
          "solve",
          [](PySolver& s, const py::object& loads, const py::object& forces,
             const py::object& lengths, const py::object& params, const py::object& activations,
             const py::object& rest_lengths, const py::object& moduli, const py::object& positions,
             bool keep) {
            Changes c;
            c.loads = Changes::items<sinew::Vec3>(loads, "loads");
            c.forces = Changes::items<double>(forces, "forces");
            c.lengths = Changes::items<double>(lengths, "lengths");
            c.params = text_map(params, "param");
            c.activations = Changes::items<double>(activations, "activations");
            c.rest_lengths = Changes::items<double>(rest_lengths, "rest_lengths");
            c.moduli = Changes::items<double>(moduli, "moduli");
            c.positions = Changes::items<sinew::Vec3>(positions, "positions");
            sinew::Result r;
            {
              py::gil_scoped_release nogil;
              std::lock_guard lock(s.mutex);
              apply(s, c, !keep);
              r = s.solver.solve();
            }
            return wrap_result(std::move(r));
          },
          "loads"_a = py::none(), "forces"_a = py::none(), "lengths"_a = py::none(),
          "params"_a = py::none(), "activations"_a = py::none(), "rest_lengths"_a = py::none(),
          "moduli"_a = py::none(), "positions"_a = py::none(), "keep"_a = false,
          "Solves the case with changed inputs and returns a Result. Each argument is "
          "optional:\n\n"
          "  loads={node: (x, y, z)}  external point loads, N (replace the case's load there)\n"
          "  forces={muscle: N}  force-source muscles' forces, N\n"
          "  lengths={muscle: mm}  length-actuator muscles' rest lengths, mm\n"
          "  params={name: value}  params (str with a unit, e.g. \"2GPa\", or a number read in "
          "the param's unit): the model is compiled again, and the kept set-up is reused when "
          "the network keeps its shape (else sinew.Error)\n"
          "  activations={muscle: 0..1}  Hill muscles' activations\n"
          "  rest_lengths={element: mm}  any element's rest length L0, mm\n"
          "  moduli={element: N/mm^2}  Young's moduli, N/mm^2 (MPa)\n"
          "  positions={grounded node: (x, y, z)}  grounded nodes' positions, mm\n\n"
          "keep=False (default): the solve's inputs are the compiled case's values with exactly "
          "these changes (the solver is reset first, params given earlier go back to their "
          "compiled values). keep=True: these changes are added to those already in effect "
          "(earlier keep=True calls and set_*()). Either way the solve starts from the last "
          "equilibrium (unless warm_start=False). Unknown names or a wrong kind of element "
          "raise sinew.Error. Releases the GIL.")
      .def(
          "set_load",
          [](PySolver& s, const std::string& node, const py::object& force) {
            const sinew::Vec3 v = vector3(force, "set_load `" + node + "`");
            py::gil_scoped_release nogil;
            std::lock_guard lock(s.mutex);
            s.solver.set_load(node, v);
          },
          "node"_a, "force"_a,
          "The external point load on `node`, (x, y, z) N; in effect until reset() or a "
          "solve() without keep=True.")
      .def(
          "set_force",
          [](PySolver& s, const std::string& muscle, const py::object& newtons) {
            const double x = number(newtons, "set_force `" + muscle + "`");
            py::gil_scoped_release nogil;
            std::lock_guard lock(s.mutex);
            s.solver.set_force(muscle, x);
          },
          "muscle"_a, "newtons"_a, "A force-source muscle's force, N.")
      .def(
          "set_length",
          [](PySolver& s, const std::string& muscle, const py::object& mm) {
            const double x = number(mm, "set_length `" + muscle + "`");
            py::gil_scoped_release nogil;
            std::lock_guard lock(s.mutex);
            s.solver.set_length(muscle, x);
          },
          "muscle"_a, "mm"_a, "A length-actuator muscle's rest length, mm.")
      .def(
          "set_activation",
          [](PySolver& s, const std::string& muscle, const py::object& activation) {
            const double x = number(activation, "set_activation `" + muscle + "`");
            py::gil_scoped_release nogil;
            std::lock_guard lock(s.mutex);
            s.solver.set_activation(muscle, x);
          },
          "muscle"_a, "activation"_a, "A Hill muscle's activation, 0..1.")
      .def(
          "set_rest_length",
          [](PySolver& s, const std::string& element, const py::object& mm) {
            const double x = number(mm, "set_rest_length `" + element + "`");
            py::gil_scoped_release nogil;
            std::lock_guard lock(s.mutex);
            s.solver.set_rest_length(element, x);
          },
          "element"_a, "mm"_a, "Any element's rest length L0, mm.")
      .def(
          "set_modulus",
          [](PySolver& s, const std::string& element, const py::object& n_per_mm2) {
            const double x = number(n_per_mm2, "set_modulus `" + element + "`");
            py::gil_scoped_release nogil;
            std::lock_guard lock(s.mutex);
            s.solver.set_modulus(element, x);
          },
          "element"_a, "n_per_mm2"_a,
          "An element's Young's modulus, N/mm^2 (laws with an EA: linear, tension_linear, "
          "toe_linear, length_actuator).")
      .def(
          "set_position",
          [](PySolver& s, const std::string& node, const py::object& mm) {
            const sinew::Vec3 v = vector3(mm, "set_position `" + node + "`");
            py::gil_scoped_release nogil;
            std::lock_guard lock(s.mutex);
            s.solver.set_position(node, v);
          },
          "node"_a, "mm"_a, "A grounded node's position, (x, y, z) mm.")
      .def(
          "set_param",
          [](PySolver& s, const std::string& name, const py::object& value) {
            const std::string text = value_text(value, "param `" + name + "`");
            py::gil_scoped_release nogil;
            std::lock_guard lock(s.mutex);
            s.solver.set_param(name, text);
            s.params[name] = text;
          },
          "name"_a, "value"_a,
          "A param's value (str with a unit, e.g. \"40mm\", or a number read in the param's "
          "unit): the model is compiled again; the kept set-up and the other changes are kept "
          "when the network keeps its shape, else sinew.Error and the solver is unchanged. "
          "Releases the GIL.")
      .def(
          "reset",
          [](PySolver& s) {
            py::gil_scoped_release nogil;
            std::lock_guard lock(s.mutex);
            apply(s, Changes{}, true);
          },
          "Back to the compiled case's values, params included (the last equilibrium stays the "
          "warm start).")
      .def_property_readonly(
          "params",
          [](PySolver& s) {
            py::gil_scoped_release nogil;
            std::lock_guard lock(s.mutex);
            return s.params;
          },
          "dict of the params set (as text) and in effect.")
      .def_property_readonly(
          "warm_solves",
          [](PySolver& s) {
            py::gil_scoped_release nogil;
            std::lock_guard lock(s.mutex);
            return s.solver.warm_solves();
          },
          "How many solves were accepted without newton's ladder (from the last equilibrium; "
          "with warm_start=False from the start geometry, reusing the set-up).")
      .def_property_readonly(
          "cold_solves",
          [](PySolver& s) {
            py::gil_scoped_release nogil;
            std::lock_guard lock(s.mutex);
            return s.solver.cold_solves();
          },
          "How many solves needed newton's whole strategy ladder from the start geometry.")
      .def("__repr__", [](const PySolver& s) {
        return "<sinew.Solver over a model of " + std::to_string(s.model->nodes().size()) +
               " nodes>";
      });

  // ---- the builder ----------------------------------------------------------------------
  py::class_<PyBuilder>(m, "_Builder",
                        "The C++ Builder; use sinew.Builder (its build() raises CompileError).")
      .def(py::init<>())
      .def(
          "node",
          [](py::object self, const std::string& name, const sinew::Vec3& position,
             const std::string& kind, double radius) {
            with_builder(self.cast<PyBuilder&>(),
                         [&](sinew::Builder& b) { b.node(name, position, kind, radius); });
            return self;
          },
          "name"_a, "position"_a, "kind"_a = "free", "radius"_a = 1.0,
          "A node at position (x, y, z) mm; kind \"free\" or \"grounded\"; radius: joint radius, "
          "mm (> 0). Returns self.")
      .def(
          "hinge",
          [](py::object self, const std::string& name, const sinew::Vec3& position,
             const sinew::Vec3& axis) {
            with_builder(self.cast<PyBuilder&>(),
                         [&](sinew::Builder& b) { b.hinge(name, position, axis); });
            return self;
          },
          "name"_a, "position"_a, "axis"_a,
          "A hinge node at position (x, y, z) mm turning about `axis`. Returns self.")
      .def(
          "slider",
          [](py::object self, const std::string& name, const sinew::Vec3& position,
             const sinew::Vec3& axis) {
            with_builder(self.cast<PyBuilder&>(),
                         [&](sinew::Builder& b) { b.slider(name, position, axis); });
            return self;
          },
          "name"_a, "position"_a, "axis"_a,
          "A slider node at position (x, y, z) mm moving along `axis`. Returns self.")
      .def(
          "insertion",
          [](py::object self, const std::string& name, const std::string& bone, double t) {
            with_builder(self.cast<PyBuilder&>(),
                         [&](sinew::Builder& b) { b.insertion(name, bone, t); });
            return self;
          },
          "name"_a, "bone"_a, "t"_a,
          "An insertion at parameter t (0..1) along bone `bone`. Returns self.")
      .def(
          "bone",
          [](py::object self, const std::string& name, const std::string& a, const std::string& b,
             double modulus, double radius) {
            with_builder(self.cast<PyBuilder&>(),
                         [&](sinew::Builder& bl) { bl.bone(name, a, b, modulus, radius); });
            return self;
          },
          "name"_a, "a"_a, "b"_a, "modulus"_a = 17000.0, "radius"_a = 1.0,
          "A bone (linear law, carries compression) between nodes a and b; modulus N/mm^2, "
          "radius mm. Returns self.")
      .def(
          "strand",
          [](py::object self, const std::string& name, const std::vector<std::string>& path,
             double rest_length, double modulus, double radius, const std::string& kind,
             const std::vector<std::string>& wraps) {
            with_builder(self.cast<PyBuilder&>(), [&](sinew::Builder& b) {
              b.strand(name, path, rest_length, modulus, radius, kind, wraps);
            });
            return self;
          },
          "name"_a, "path"_a, "rest_length"_a = 0.0, "modulus"_a = 1000.0, "radius"_a = 0.5,
          "kind"_a = "tendon", "wraps"_a = std::vector<std::string>{},
          "A tension-only strand along `path` (node names): rest_length mm (0: its start "
          "length), modulus N/mm^2 (default 1000 = 1 GPa), radius mm (default 0.5); kind "
          "\"tendon\", \"ligament\" or \"pulley\"; wraps: one surface name per segment (\"\" for "
          "none) or empty. Returns self.")
      .def(
          "muscle",
          [](py::object self, const std::string& name, const std::string& origin,
             const std::string& insertion, double force) {
            with_builder(self.cast<PyBuilder&>(),
                         [&](sinew::Builder& b) { b.muscle(name, origin, insertion, force); });
            return self;
          },
          "name"_a, "origin"_a, "insertion"_a, "force"_a,
          "A force-source muscle from `origin` to `insertion` pulling with `force` N. Returns "
          "self.")
      .def(
          "sphere",
          [](py::object self, const std::string& name, const sinew::Vec3& center, double radius) {
            with_builder(self.cast<PyBuilder&>(),
                         [&](sinew::Builder& b) { b.sphere(name, center, radius); });
            return self;
          },
          "name"_a, "center"_a, "radius"_a,
          "A fixed sphere: center (x, y, z) mm, radius mm. Returns self.")
      .def(
          "cylinder",
          [](py::object self, const std::string& name, const sinew::Vec3& point,
             const sinew::Vec3& axis, double radius) {
            with_builder(self.cast<PyBuilder&>(),
                         [&](sinew::Builder& b) { b.cylinder(name, point, axis, radius); });
            return self;
          },
          "name"_a, "point"_a, "axis"_a, "radius"_a,
          "A fixed cylinder through point (x, y, z) mm along `axis`, radius mm. Returns self.")
      .def(
          "load",
          [](py::object self, const std::string& node, const sinew::Vec3& force) {
            with_builder(self.cast<PyBuilder&>(), [&](sinew::Builder& b) { b.load(node, force); });
            return self;
          },
          "node"_a, "force"_a,
          "A point load (x, y, z) N on `node` in the default case. Returns self.")
      .def(
          "source",
          [](PyBuilder& b) {
            std::string out;
            with_builder(b, [&](sinew::Builder& bl) { out = bl.source(); });
            return out;
          },
          "The sinew script written so far.")
      .def(
          "_build",
          [](PyBuilder& b, const py::object& params, const py::object& variants,
             const py::object& import_paths, const py::object& warnings, bool lint) {
            const sinew::CompileOptions options =
                compile_options(params, variants, import_paths, warnings, lint);
            sinew::Compilation c;
            with_builder(b, [&](sinew::Builder& bl) { c = bl.build(options); });
            return wrap_compilation(std::move(c));
          },
          "params"_a = py::none(), "variants"_a = py::none(), "import_paths"_a = py::none(),
          "warnings"_a = py::none(), "lint"_a = false,
          "Compiles source(): (Model or None, Diagnostics). Use Builder.build().");
}
