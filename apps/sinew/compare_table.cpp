// The comparison table: parsing the published CSV, pairing it with simulated tensions, and
// rendering as aligned text, CSV or JSON.
#include "apps/sinew/compare_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include "support/json_writer.hpp"

namespace sinew::cli::compare {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  size_t start = 0;
  for (size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == sep) {
      out.push_back(trim(line.substr(start, i - start)));
      start = i + 1;
    }
  }
  return out;
}

std::optional<double> parse_number(std::string_view s) {
  s = trim(s);
  if (s.empty()) return std::nullopt;
  double v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

const char* const kColumns[] = {"case", "inputs", "element", "model1_N", "model2_N", "pct_change"};

// A number cell: empty or "n/a" is "not published"; anything else must parse.
bool number_cell(std::string_view cell, std::optional<double>& out) {
  if (cell.empty() || cell == "n/a" || cell == "NA") return true;
  out = parse_number(cell);
  return out.has_value();
}

std::optional<double> mean(const std::vector<double>& xs) {
  if (xs.empty()) return std::nullopt;
  double sum = 0;
  for (double x : xs) sum += x;
  return sum / static_cast<double>(xs.size());
}

std::string cell(const std::optional<double>& v, int digits = 1) {
  return v ? fmt::format("{:.{}f}", *v, digits) : std::string("-");
}

std::string signed_cell(const std::optional<double>& v, int digits = 1) {
  return v ? fmt::format("{:+.{}f}", *v, digits) : std::string("-");
}

void optional_field(support::JsonWriter& w, std::string_view key, const std::optional<double>& v) {
  w.key(key);
  if (v)
    w.value(*v);
  else
    w.null();
}

}  // namespace

std::optional<std::vector<ReferenceRow>> parse_reference(std::string_view text,
                                                         ReferenceError& error) {
  std::vector<ReferenceRow> rows;
  std::map<std::string, size_t, std::less<>> column;
  int line_no = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    auto cells = split(line, ',');
    if (column.empty()) {  // the header
      for (size_t i = 0; i < cells.size(); ++i) column.emplace(std::string(cells[i]), i);
      for (const char* c : kColumns) {
        if (!column.count(c)) {
          error = {line_no, fmt::format("the header has no `{}` column", c)};
          return std::nullopt;
        }
      }
      continue;
    }
    if (cells.size() != column.size()) {
      error = {line_no,
               fmt::format("{} cells where the header has {}", cells.size(), column.size())};
      return std::nullopt;
    }
    ReferenceRow r;
    r.line = line_no;
    r.case_name = std::string(cells[column.find("case")->second]);
    r.inputs = std::string(cells[column.find("inputs")->second]);
    r.element = std::string(cells[column.find("element")->second]);
    bool ok = number_cell(cells[column.find("model1_N")->second], r.model1) &&
              number_cell(cells[column.find("model2_N")->second], r.model2) &&
              number_cell(cells[column.find("pct_change")->second], r.pct);
    if (!ok || r.case_name.empty() || r.element.empty()) {
      error = {line_no, "a row needs a case, an element and numbers (or blanks) for the values"};
      return std::nullopt;
    }
    rows.push_back(std::move(r));
  }
  if (column.empty()) {
    error = {line_no, "no header line"};
    return std::nullopt;
  }
  return rows;
}

std::optional<std::vector<std::pair<std::string, double>>> parse_inputs(std::string_view text) {
  std::vector<std::pair<std::string, double>> out;
  for (std::string_view item : split(trim(text), ' ')) {
    if (item.empty()) continue;
    size_t eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0) return std::nullopt;
    auto v = parse_number(item.substr(eq + 1));
    if (!v) return std::nullopt;
    out.emplace_back(std::string(item.substr(0, eq)), *v);
  }
  return out;
}

std::pair<std::string, std::string> element_names(std::string_view element) {
  size_t slash = element.find('/');
  if (slash == std::string_view::npos) return {std::string(element), std::string(element)};
  return {std::string(trim(element.substr(0, slash))),
          std::string(trim(element.substr(slash + 1)))};
}

std::optional<double> percent_change(double a, double b) {
  if (std::abs(a) < 0.05) return std::nullopt;
  return (b - a) / a * 100.0;
}

Table build(const std::vector<ReferenceRow>& reference, const TensionLookup& model1,
            const TensionLookup& model2) {
  Table t;
  std::vector<std::string> order;
  for (const ReferenceRow& ref : reference) {
    Row r;
    r.case_name = ref.case_name;
    r.element = ref.element;
    std::tie(r.name1, r.name2) = element_names(ref.element);
    r.model1 = model1(ref.case_name, r.name1);
    r.model2 = model2(ref.case_name, r.name2);
    if (r.model1 && r.model2) r.pct = percent_change(*r.model1, *r.model2);
    r.paper1 = ref.model1;
    r.paper2 = ref.model2;
    r.paper_pct = ref.pct;
    if (r.model1 && r.paper1) r.diff1 = *r.model1 - *r.paper1;
    if (r.model2 && r.paper2) r.diff2 = *r.model2 - *r.paper2;
    if (std::find(order.begin(), order.end(), r.case_name) == order.end())
      order.push_back(r.case_name);
    t.rows.push_back(std::move(r));
  }
  for (const std::string& c : order) {
    CaseSummary s;
    s.case_name = c;
    std::vector<double> e1, e2, pct, paper_pct;
    for (const Row& r : t.rows) {
      if (r.case_name != c) continue;
      ++s.rows;
      if (r.diff1) e1.push_back(std::abs(*r.diff1));
      if (r.diff2) e2.push_back(std::abs(*r.diff2));
      if (r.pct) pct.push_back(std::abs(*r.pct));
      if (r.paper_pct) paper_pct.push_back(std::abs(*r.paper_pct));
    }
    s.mae1 = mean(e1);
    s.mae2 = mean(e2);
    s.effect = mean(pct);
    s.paper_effect = mean(paper_pct);
    t.cases.push_back(s);
  }
  return t;
}

std::string render_table(const Table& t) {
  std::string out = fmt::format("{:<5} {:<7} {:>9} {:>9} {:>9} | {:>9} {:>9} {:>9} | {:>8} {:>8}\n",
                                "case", "element", "M1 [N]", "M2 [N]", "change %", "paper M1",
                                "paper M2", "paper %", "dM1 [N]", "dM2 [N]");
  std::string last_case;
  for (const Row& r : t.rows) {
    if (!last_case.empty() && r.case_name != last_case) out += "\n";
    last_case = r.case_name;
    out += fmt::format("{:<5} {:<7} {:>9} {:>9} {:>9} | {:>9} {:>9} {:>9} | {:>8} {:>8}\n",
                       r.case_name, r.element, cell(r.model1), cell(r.model2), signed_cell(r.pct),
                       cell(r.paper1), cell(r.paper2), signed_cell(r.paper_pct),
                       signed_cell(r.diff1), signed_cell(r.diff2));
  }
  out += fmt::format("\n{:<5} {:>12} {:>12} {:>16} {:>16}\n", "case", "MAE M1 [N]", "MAE M2 [N]",
                     "mean |chg| %", "paper |chg| %");
  for (const CaseSummary& s : t.cases)
    out += fmt::format("{:<5} {:>12} {:>12} {:>16} {:>16}\n", s.case_name, cell(s.mae1, 2),
                       cell(s.mae2, 2), cell(s.effect), cell(s.paper_effect));
  if (t.findings.empty()) return out;
  auto status = [](const std::optional<bool>& b) { return b ? (*b ? "holds" : "fails") : "?"; };
  out +=
      fmt::format("\n{:<6} {:<6} {:>9} {:>9}  {}\n", "sinew", "paper", "value", "paper", "finding");
  for (const FindingRow& f : t.findings)
    out += fmt::format("{:<6} {:<6} {:>9} {:>9}  {}: {}\n", status(f.holds), status(f.paper_holds),
                       cell(f.value, 2), cell(f.paper_value, 2), f.id, f.text);
  return out;
}

std::string render_csv(const Table& t) {
  auto num = [](const std::optional<double>& v) {
    return v ? fmt::format("{:.4f}", *v) : std::string();
  };
  std::string out =
      "case,element,model1_N,model2_N,pct_change,paper_model1_N,paper_model2_N,paper_pct_change,"
      "diff_model1_N,diff_model2_N\n";
  for (const Row& r : t.rows)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", r.case_name, r.element, num(r.model1),
                       num(r.model2), num(r.pct), num(r.paper1), num(r.paper2), num(r.paper_pct),
                       num(r.diff1), num(r.diff2));
  return out;
}

std::string render_json(const Table& t) {
  support::JsonWriter w;
  w.begin_object().field("sinew_compare_version", 1);
  w.field("model1", t.model1_label).field("model2", t.model2_label);
  w.key("rows").begin_array();
  for (const Row& r : t.rows) {
    w.begin_object().field("case", r.case_name).field("element", r.element);
    w.field("model1_element", r.name1).field("model2_element", r.name2);
    optional_field(w, "model1_N", r.model1);
    optional_field(w, "model2_N", r.model2);
    optional_field(w, "pct_change", r.pct);
    optional_field(w, "paper_model1_N", r.paper1);
    optional_field(w, "paper_model2_N", r.paper2);
    optional_field(w, "paper_pct_change", r.paper_pct);
    optional_field(w, "diff_model1_N", r.diff1);
    optional_field(w, "diff_model2_N", r.diff2);
    w.end_object();
  }
  w.end_array().key("cases").begin_array();
  for (const CaseSummary& s : t.cases) {
    w.begin_object().field("case", s.case_name).field("rows", s.rows);
    optional_field(w, "mae_model1_N", s.mae1);
    optional_field(w, "mae_model2_N", s.mae2);
    optional_field(w, "mean_abs_pct_change", s.effect);
    optional_field(w, "paper_mean_abs_pct_change", s.paper_effect);
    w.end_object();
  }
  w.end_array();
  if (!t.findings.empty()) {  // only with --findings: the key is absent otherwise
    w.key("findings").begin_array();
    auto flag = [&](const char* key, const std::optional<bool>& b) {
      w.key(key);
      b ? w.value(*b) : w.null();
    };
    for (const FindingRow& f : t.findings) {
      w.begin_object().field("id", f.id).field("text", f.text);
      flag("holds", f.holds);
      flag("paper_holds", f.paper_holds);
      optional_field(w, "value", f.value);
      optional_field(w, "paper_value", f.paper_value);
      w.end_object();
    }
    w.end_array();
  }
  w.end_object();
  return w.take() + "\n";
}

}  // namespace sinew::cli::compare
