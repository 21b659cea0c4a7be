// Findings as data: the JSON file, the expression parser (recursive descent, depth-bounded)
// and the evaluation on a comparison table. Unknown values propagate as nullopt.
#include "apps/sinew/compare_findings.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

namespace sinew::cli::compare {

struct Expr {
  enum class Kind { number, negate, negation, binary, call } kind = Kind::number;
  double number = 0;
  std::string op;                  ///< binary: + - * / < <= > >= == != && ||; call: its name
  std::vector<std::string> words;  ///< call: case / element arguments, as written
  std::vector<std::shared_ptr<const Expr>> args;  ///< negate/negation: 1; binary: 2; call
  size_t offset = 0;                              ///< in the expression text (for name errors)
};

namespace {

using Ptr = std::shared_ptr<const Expr>;
constexpr int kMaxDepth = 64;

// Functions over the table and the words they take (case, element): -1 for expression args.
const std::map<std::string, int> kTableFunctions = {{"T1", 2},     {"T2", 2},   {"pct", 2},
                                                    {"effect", 1}, {"mae1", 1}, {"mae2", 1}};
const std::set<std::string> kMathFunctions = {"abs", "min", "max", "slack_count"};

struct ParseError {
  size_t offset;
  std::string message;
};

class Parser {
 public:
  explicit Parser(std::string_view s) : s_(s) {}
  Ptr parse() {
    Ptr e = binary(0, 0);
    skip();
    if (i_ < s_.size()) fail(fmt::format("unexpected `{}`", s_[i_]));
    return e;
  }

 private:
  std::string_view s_;
  size_t i_ = 0;

  [[noreturn]] void fail(const std::string& message) const { throw ParseError{i_, message}; }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
  }
  bool eat(std::string_view t) {
    skip();
    if (s_.substr(i_, t.size()) != t) return false;
    i_ += t.size();
    return true;
  }
  // Binary operators by precedence level, loosest first.
  static const std::vector<std::vector<std::string>>& levels() {
    static const std::vector<std::vector<std::string>> l = {
        {"||"}, {"&&"}, {"<=", ">=", "==", "!=", "<", ">"}, {"+", "-"}, {"*", "/"}};
    return l;
  }
  Ptr binary(size_t level, int depth) {
    if (level == levels().size()) return unary(depth);
    Ptr left = binary(level + 1, depth);
    for (;;) {
      std::string op;
      for (const auto& o : levels()[level])
        if (eat(o)) {
          op = o;
          break;
        }
      if (op.empty()) return left;
      if (level == 2 && left->kind == Expr::Kind::binary && left->op.find_first_of("<>=!") == 0)
        fail("comparisons do not chain: write `a < b && b < c`");
      Ptr right = binary(level + 1, depth);
      auto e = std::make_shared<Expr>();
      e->kind = Expr::Kind::binary;
      e->op = op;
      e->args = {left, right};
      left = e;
    }
  }
  Ptr unary(int depth) {
    if (depth > kMaxDepth) fail(fmt::format("nested more than {} deep", kMaxDepth));
    if (eat("-") || eat("!")) {
      auto e = std::make_shared<Expr>();
      e->kind = s_[i_ - 1] == '-' ? Expr::Kind::negate : Expr::Kind::negation;
      e->args = {unary(depth + 1)};
      return e;
    }
    return primary(depth);
  }
  Ptr primary(int depth) {
    skip();
    if (eat("(")) {
      Ptr e = binary(0, depth + 1);
      if (!eat(")")) fail("expected `)`");
      return e;
    }
    if (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.'))
      return number();
    size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
      ++i_;
    if (start == i_)
      fail(i_ < s_.size() ? fmt::format("unexpected `{}`", s_[i_])
                          : std::string("expected a value"));
    auto e = std::make_shared<Expr>();
    e->kind = Expr::Kind::call;
    e->op = std::string(s_.substr(start, i_ - start));
    e->offset = start;
    if (!eat("(")) fail(fmt::format("expected `(` after `{}`", e->op));
    if (auto t = kTableFunctions.find(e->op); t != kTableFunctions.end())
      words(*e, t->second);
    else if (kMathFunctions.count(e->op))
      expression_args(*e, depth);
    else {
      i_ = start;
      fail(
          fmt::format("unknown function `{}` (T1, T2, pct, effect, mae1, mae2, slack_count, "
                      "abs, min, max)",
                      e->op));
    }
    return e;
  }
  Ptr number() {
    size_t start = i_;
    while (i_ < s_.size() &&
           (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.' || s_[i_] == 'e' ||
            s_[i_] == 'E' || ((s_[i_] == '-' || s_[i_] == '+') && (s_[i_ - 1] | 32) == 'e')))
      ++i_;
    auto e = std::make_shared<Expr>();
    auto [end, ec] = std::from_chars(s_.data() + start, s_.data() + i_, e->number);
    if (ec != std::errc() || end != s_.data() + i_ || !std::isfinite(e->number)) {
      i_ = start;
      fail("not a finite number");
    }
    return e;
  }
  void words(Expr& e, int count) {
    for (int k = 0; k < count; ++k) {
      skip();
      size_t start = i_;
      while (i_ < s_.size() && s_[i_] != ',' && s_[i_] != ')') ++i_;
      std::string_view w = s_.substr(start, i_ - start);
      while (!w.empty() && (w.back() == ' ' || w.back() == '\t')) w.remove_suffix(1);
      if (w.empty()) fail(k == 0 ? "expected a case name" : "expected an element name");
      e.words.emplace_back(w);
      if (k + 1 < count && !eat(","))
        fail(fmt::format("`{}` takes {} arguments (case{})", e.op, count,
                         count == 2 ? ", element" : ""));
    }
    if (!eat(")"))
      fail(fmt::format("expected `)`: `{}` takes {} argument{}", e.op, count,
                       count == 1 ? "" : "s"));
  }
  void expression_args(Expr& e, int depth) {
    do e.args.push_back(binary(0, depth + 1));
    while (eat(","));
    if (!eat(")")) fail("expected `,` or `)`");
    size_t n = e.args.size();
    bool one = e.op == "abs" || e.op == "slack_count";
    if (one && n != 1) fail(fmt::format("`{}` takes one argument", e.op));
  }
};

// The evaluation of one expression on one table.
class Evaluator {
 public:
  Evaluator(const Table& t, Values v) : t_(t), published_(v == Values::published) {}
  std::optional<double> operator()(const Expr& e) const {
    switch (e.kind) {
      case Expr::Kind::number:
        return e.number;
      case Expr::Kind::negate: {
        auto x = (*this)(*e.args[0]);
        return x ? std::optional(-*x) : std::nullopt;
      }
      case Expr::Kind::negation: {
        auto x = (*this)(*e.args[0]);
        return x ? std::optional(*x != 0 ? 0.0 : 1.0) : std::nullopt;
      }
      case Expr::Kind::binary:
        return binary(e);
      case Expr::Kind::call:
        return e.words.empty() && !kTableFunctions.count(e.op) ? math(e) : table(e);
    }
    return std::nullopt;
  }

 private:
  const Table& t_;
  bool published_;

  std::optional<double> binary(const Expr& e) const {
    auto a = (*this)(*e.args[0]);
    if (e.op == "&&" && a && *a == 0) return 0.0;  // known false either way
    if (e.op == "||" && a && *a != 0) return 1.0;
    auto b = (*this)(*e.args[1]);
    if (e.op == "&&" && b && *b == 0) return 0.0;
    if (e.op == "||" && b && *b != 0) return 1.0;
    if (!a || !b) return std::nullopt;
    const double x = *a, y = *b;
    if (e.op == "+") return x + y;
    if (e.op == "-") return x - y;
    if (e.op == "*") return x * y;
    if (e.op == "/") return y != 0 ? std::optional(x / y) : std::nullopt;
    if (e.op == "<") return x < y;
    if (e.op == "<=") return x <= y;
    if (e.op == ">") return x > y;
    if (e.op == ">=") return x >= y;
    if (e.op == "==") return x == y;
    if (e.op == "!=") return x != y;
    return (e.op == "&&") ? (x != 0 && y != 0) : (x != 0 || y != 0);
  }
  std::optional<double> math(const Expr& e) const {
    if (e.op == "slack_count") {
      auto threshold = (*this)(*e.args[0]);
      if (!threshold) return std::nullopt;
      int n = 0;
      for (const Row& r : t_.rows)
        for (const auto& v :
             published_ ? std::array{r.paper1, r.paper2} : std::array{r.model1, r.model2}) {
          if (!v) return std::nullopt;
          n += *v < *threshold ? 1 : 0;
        }
      return n;
    }
    std::vector<double> xs;
    for (const auto& a : e.args) {
      auto x = (*this)(*a);
      if (!x) return std::nullopt;
      xs.push_back(*x);
    }
    if (e.op == "abs") return std::abs(xs[0]);
    return e.op == "min" ? *std::min_element(xs.begin(), xs.end())
                         : *std::max_element(xs.begin(), xs.end());
  }
  std::optional<double> table(const Expr& e) const {
    if (e.words.size() == 2) {
      for (const Row& r : t_.rows)
        if (r.case_name == e.words[0] && r.element == e.words[1]) {
          if (e.op == "pct") return published_ ? r.paper_pct : r.pct;
          if (e.op == "T1") return published_ ? r.paper1 : r.model1;
          return published_ ? r.paper2 : r.model2;
        }
      return std::nullopt;
    }
    for (const CaseSummary& c : t_.cases)
      if (c.case_name == e.words[0]) {
        if (e.op == "effect") return published_ ? c.paper_effect : c.effect;
        if (published_) return 0.0;  // the paper against itself
        return e.op == "mae1" ? c.mae1 : c.mae2;
      }
    return std::nullopt;
  }
};

// The JSON string `s` as written in `text`: the offset of its first character (after the
// quote), or npos. Expressions hold no escapes in practice; one that does is found by value.
size_t locate(std::string_view text, const std::string& s, size_t from) {
  std::string quoted = nlohmann::json(s).dump();
  size_t at = text.find(quoted, from);
  return at == std::string_view::npos ? at : at + 1;
}

void walk(const Expr& e, const std::function<void(const Expr&)>& f) {
  f(e);
  for (const auto& a : e.args) walk(*a, f);
}

}  // namespace

std::optional<std::vector<Finding>> parse_findings(std::string_view text, FindingsError& error) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  auto bad = [&](const std::string& message, size_t at = 0, size_t length = 0) {
    error = {at, length, message};
    return std::nullopt;
  };
  if (j.is_discarded()) return bad("not valid JSON");
  if (!j.is_object() || !j.contains("findings") || !j["findings"].is_array())
    return bad("expected an object with a `findings` array");
  if (j.value("sinew_findings_version", 0) != 1) return bad("`sinew_findings_version` must be 1");
  std::vector<Finding> out;
  std::set<std::string> ids;
  size_t cursor = 0;
  const std::set<std::string> keys = {"id", "text", "holds", "value", "measured", "note"};
  for (const auto& f : j["findings"]) {
    std::string where = fmt::format("finding {}", out.size() + 1);
    if (!f.is_object()) return bad(where + ": expected an object");
    for (const auto& [k, v] : f.items())
      if (!keys.count(k))
        return bad(
            fmt::format("{}: unknown key `{}` (id, text, holds, value, measured, note)", where, k));
    for (const char* k : {"id", "text", "holds"})
      if (!f.contains(k) || !f[k].is_string() || f[k].get<std::string>().empty())
        return bad(fmt::format("{}: `{}` must be a non-empty string", where, k));
    Finding x;
    x.id = f["id"];
    x.text = f["text"];
    if (x.id.find_first_of(",\" \n") != std::string::npos || !ids.insert(x.id).second)
      return bad(
          fmt::format("{}: id `{}` is repeated or holds a comma, quote or blank", where, x.id));
    if (f.contains("measured")) {
      if (!f["measured"].is_boolean()) return bad(where + ": `measured` must be true or false");
      x.measured = f["measured"].get<bool>();
    }
    for (const char* k : {"holds", "value"}) {
      if (!f.contains(k)) continue;
      if (!f[k].is_string()) return bad(fmt::format("{}: `{}` must be a string", where, k));
      std::string src = f[k];
      size_t at = locate(text, src, cursor);
      if (at != std::string_view::npos) cursor = at;
      try {
        Ptr e = Parser(src).parse();
        (k == std::string("holds") ? x.holds : x.value) = e;
        (k == std::string("holds") ? x.holds_text : x.value_text) = src;
      } catch (const ParseError& p) {
        bool found = at != std::string_view::npos;
        return bad(fmt::format("finding `{}`: {}", x.id, p.message),
                   found ? at + std::min(p.offset, src.size()) : 0, found ? 1 : 0);
      }
    }
    out.push_back(std::move(x));
  }
  return out;
}

std::optional<FindingsError> check_names(const std::vector<Finding>& findings,
                                         const std::vector<ReferenceRow>& reference,
                                         std::string_view text) {
  std::set<std::pair<std::string, std::string>> rows;
  std::set<std::string> cases;
  for (const auto& r : reference) {
    rows.insert({r.case_name, r.element});
    cases.insert(r.case_name);
  }
  size_t cursor = 0;
  for (const Finding& f : findings)
    for (const auto* src : {&f.holds_text, &f.value_text}) {
      const Ptr& e = src == &f.holds_text ? f.holds : f.value;
      if (!e) continue;
      size_t at = locate(text, *src, cursor);
      if (at != std::string_view::npos) cursor = at;
      std::optional<FindingsError> error;
      walk(*e, [&](const Expr& x) {
        if (error || x.words.empty()) return;
        bool ok = x.words.size() == 2 ? rows.count({x.words[0], x.words[1]}) > 0
                                      : cases.count(x.words[0]) > 0;
        if (ok) return;
        std::string what = x.words.size() == 2 ? fmt::format("no row of case `{}`, element `{}`",
                                                             x.words[0], x.words[1])
                                               : fmt::format("no case `{}`", x.words[0]);
        bool found = at != std::string_view::npos;
        error = FindingsError{found ? at + x.offset : 0, found ? x.op.size() : 0,
                              fmt::format("finding `{}`: the reference table has {}", f.id, what)};
      });
      if (error) return error;
    }
  return std::nullopt;
}

FindingResult evaluate(const Finding& finding, const Table& table, Values values) {
  Evaluator eval(table, values);
  FindingResult r;
  if (auto h = eval(*finding.holds)) r.holds = *h != 0;
  if (finding.value) r.value = eval(*finding.value);
  return r;
}

void add_findings(Table& table, const std::vector<Finding>& findings) {
  for (const Finding& f : findings) {
    FindingResult sim = evaluate(f, table, Values::simulated);
    FindingResult pub = evaluate(f, table, Values::published);
    table.findings.push_back({f.id, f.text, sim.holds, pub.holds, sim.value, pub.value});
  }
}

}  // namespace sinew::cli::compare
