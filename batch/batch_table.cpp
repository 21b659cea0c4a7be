#include "batch/batch_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "engine/session.hpp"
#include "report/engine_names.hpp"

namespace sinew::cli::batch {
namespace {

using Json = nlohmann::ordered_json;
constexpr std::string_view kCsvMagic = "# sinew-batch ";

// One line per row: a newline in a message or a name would break reading the table back.
std::string one_line(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return out;
}

std::string csv_text(std::string_view s) {
  std::string flat = one_line(s);
  if (flat.find_first_of(",\"") == std::string::npos) return flat;
  std::string out = "\"";
  for (char c : flat) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_num(std::optional<double> v) {
  return v && std::isfinite(*v) ? fmt::format("{}", *v) : std::string();
}

Json json_num(std::optional<double> v) { return v && std::isfinite(*v) ? Json(*v) : Json(nullptr); }

// The entity columns of a `--table NAME` table: those of `sinew run --csv-table NAME`.
std::vector<std::string> entity_columns(const Plan& plan) {
  std::vector<std::string> cols;
  std::string_view all = csv_table_columns(plan.table);
  while (!all.empty()) {
    size_t comma = std::min(all.find(','), all.size());
    cols.emplace_back(all.substr(0, comma));
    all.remove_prefix(std::min(comma + 1, all.size()));
  }
  return cols;
}

std::vector<std::string> columns(const Plan& plan) {
  std::vector<std::string> cols{"run", "file"};
  for (const auto& v : plan.variant_columns()) cols.push_back("variant." + v);
  for (const auto& p : plan.params) cols.push_back("param." + p.column());
  cols.emplace_back("case");
  if (plan.table.empty()) {
    for (const char* c : {"element", "kind", "tension_N", "slack"}) cols.emplace_back(c);
  } else {
    for (auto& c : entity_columns(plan)) cols.push_back(std::move(c));
  }
  for (const char* c : {"converged", "residual_N", "iterations", "status", "message", "run_rows"})
    cols.emplace_back(c);
  return cols;
}

Json json_cell(const Cell& cell) {
  struct Visit {
    Json operator()(std::monostate) const { return nullptr; }
    Json operator()(double v) const { return std::isfinite(v) ? Json(v) : Json(nullptr); }
    Json operator()(long long v) const { return v; }
    Json operator()(bool v) const { return v; }
    Json operator()(const std::string& s) const { return one_line(s); }
  };
  return std::visit(Visit{}, cell);
}

// The entity fields of a `--table` row: its cells, or empty fields on a failure row.
std::string csv_entity(const Plan& plan, const Row& r) {
  std::string out;
  const size_t n = entity_columns(plan).size();
  for (size_t i = 0; i < n; ++i) {
    const Cell* c = i < r.cells.size() ? &r.cells[i] : nullptr;
    const auto* text = c ? std::get_if<std::string>(c) : nullptr;
    out += "," + (text ? csv_text(*text) : c ? csv_cell(*c) : std::string());  // one line
  }
  return out;
}

// The variant columns of one run: its choice, or empty where its file has no such variant.
std::vector<std::string> variant_cells(const Plan& plan, const RunKey& key) {
  std::vector<std::string> cells;
  for (const auto& name : plan.variant_columns()) {
    std::string cell;
    for (const auto& [v, choice] : key.variants)
      if (v == name) cell = choice;
    cells.push_back(cell);
  }
  return cells;
}

std::string csv_row(const Plan& plan, const RunKey& key, const Row& r, size_t run_rows) {
  std::string line = fmt::format("{},{}", key.run, csv_text(plan.files[key.file].path));
  for (const auto& cell : variant_cells(plan, key)) line += "," + csv_text(cell);
  for (double v : key.params) line += "," + csv_num(v);
  line += "," + csv_text(r.case_name);
  if (plan.table.empty()) {
    line += fmt::format(",{},{},{},{}", csv_text(r.element), r.kind, csv_num(r.tension),
                        r.slack ? (*r.slack ? "true" : "false") : "");
  } else {
    line += csv_entity(plan, r);
  }
  line += fmt::format(",{},{},{},{},{},{}\n", r.converged ? "true" : "false", csv_num(r.residual),
                      r.iterations ? std::to_string(*r.iterations) : "", r.status,
                      csv_text(r.message), run_rows);
  return line;
}

std::string jsonl_row(const Plan& plan, const RunKey& key, const Row& r, size_t run_rows) {
  Json j{{"run", key.run}, {"file", plan.files[key.file].path}};
  Json variants = Json::object();
  auto cells = variant_cells(plan, key);
  auto names = plan.variant_columns();
  for (size_t i = 0; i < names.size(); ++i)
    variants[names[i]] = cells[i].empty() ? Json(nullptr) : Json(cells[i]);
  Json params = Json::object();
  for (size_t i = 0; i < key.params.size(); ++i)
    params[plan.params[i].column()] = json_num(key.params[i]);
  j["variants"] = variants;
  j["params"] = params;
  j["case"] = r.case_name.empty() ? Json(nullptr) : Json(r.case_name);
  if (plan.table.empty()) {
    j["element"] = r.element.empty() ? Json(nullptr) : Json(r.element);
    j["kind"] = r.kind.empty() ? Json(nullptr) : Json(r.kind);
    j["tension_N"] = json_num(r.tension);
    j["slack"] = r.slack ? Json(*r.slack) : Json(nullptr);
  } else {
    auto cols = entity_columns(plan);
    for (size_t i = 0; i < cols.size(); ++i)
      j[cols[i]] = i < r.cells.size() ? json_cell(r.cells[i]) : Json(nullptr);
  }
  j["converged"] = r.converged;
  j["residual_N"] = json_num(r.residual);
  j["iterations"] = r.iterations ? Json(*r.iterations) : Json(nullptr);
  j["status"] = r.status;
  j["message"] = one_line(r.message);
  j["run_rows"] = run_rows;
  return j.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

// Splits one CSV line into fields (RFC 4180 quoting, no embedded newlines).
std::vector<std::string> csv_fields(std::string_view line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

bool parse_header(const std::string& json_text, Table& t, std::string& why) {
  try {
    Json h = Json::parse(json_text);
    if (!h.contains("sinew_batch_version")) {
      why = "its first line is not a sinew batch header";
      return false;
    }
    if (h.at("sinew_batch_version").get<int>() != kBatchTableVersion) {
      why = fmt::format("it is a version {} batch table; this sinew reads version {}",
                        h.at("sinew_batch_version").dump(), kBatchTableVersion);
      return false;
    }
    t.plan_hash = h.at("plan_hash").get<std::string>();
    t.total_runs = h.at("total_runs").get<size_t>();
    t.shard.index = h.at("shard").at(0).get<size_t>();
    t.shard.count = h.at("shard").at(1).get<size_t>();
    auto plan = plan_from_json(h.at("plan").dump());
    if (!plan) {
      why = "its header holds no valid plan";
      return false;
    }
    t.plan = std::move(*plan);
    return true;
  } catch (const nlohmann::json::exception& e) {
    why = fmt::format("its header is not valid JSON ({})", e.what());
    return false;
  }
}

bool whole_number(const std::string& field, size_t& n) {
  auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), n);
  return ec == std::errc() && end == field.data() + field.size();
}

// What one row says of its run.
struct RowInfo {
  size_t run = 0;
  size_t run_rows = 0;  ///< the number of rows its run has
  bool failed = false;
};

// Column positions of a CSV table (from its column line).
struct Columns {
  size_t status = 0, run_rows = 0;
};

// Reads the run number, row count and status of one row; false if the line is not a row.
bool parse_row(std::string_view line, Format format, const Columns& cols, RowInfo& info) {
  try {
    if (format == Format::jsonl) {
      Json j = Json::parse(line);
      info.run = j.at("run").get<size_t>();
      info.run_rows = j.at("run_rows").get<size_t>();
      info.failed = j.at("status").get<std::string>() != "converged";
      return true;
    }
    auto fields = csv_fields(line);
    if (fields.size() <= std::max(cols.status, cols.run_rows)) return false;
    if (!whole_number(fields[0], info.run) || !whole_number(fields[cols.run_rows], info.run_rows))
      return false;
    info.failed = fields[cols.status] != "converged";
    return true;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

// Splits `text` into complete lines (each with its '\n'); a last line without one is torn.
std::vector<std::string_view> lines_of(std::string_view text, bool& torn) {
  std::vector<std::string_view> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) {
      torn = true;
      break;
    }
    lines.push_back(text.substr(start, nl + 1 - start));
    start = nl + 1;
  }
  return lines;
}

}  // namespace

std::string_view format_name(Format f) { return f == Format::csv ? "csv" : "jsonl"; }

std::string header_text(const Plan& plan, Format format, const Shard& shard) {
  Json h{{"sinew_batch_version", kBatchTableVersion},
         {"sinew_version", std::string(version())},
         {"format", std::string(format_name(format))},
         {"plan_hash", plan_hash(plan)},
         {"total_runs", plan.total()},
         {"shard", {shard.index, shard.count}},
         {"plan", Json::parse(plan_json(plan))}};
  if (format == Format::jsonl) return h.dump() + "\n";
  std::string out = std::string(kCsvMagic) + h.dump() + "\n";
  auto cols = columns(plan);
  for (size_t i = 0; i < cols.size(); ++i) out += (i ? "," : "") + csv_text(cols[i]);
  return out + "\n";
}

std::string render_run(const Plan& plan, const RunKey& key, const std::vector<Row>& rows,
                       Format format) {
  std::string out;
  for (const auto& r : rows)
    out += format == Format::csv ? csv_row(plan, key, r, rows.size())
                                 : jsonl_row(plan, key, r, rows.size());
  return out;
}

std::optional<Table> read_table(const std::string& text, std::string& why) {
  Table t;
  auto lines = lines_of(text, t.torn);
  if (lines.empty()) {
    why = "it is empty or has no complete header line";
    return std::nullopt;
  }
  std::string_view first = lines[0];
  size_t body = 1;
  if (first.starts_with(kCsvMagic)) {
    t.format = Format::csv;
    first.remove_prefix(kCsvMagic.size());
    body = 2;
  } else {
    t.format = Format::jsonl;
  }
  if (!parse_header(std::string(first), t, why)) return std::nullopt;
  if (lines.size() < body) {
    why = "it has no column line";
    return std::nullopt;
  }
  Columns cols;
  if (t.format == Format::csv) {
    auto names = csv_fields(lines[1].substr(0, lines[1].size() - 1));
    auto at = [&](std::string_view name) {
      return static_cast<size_t>(std::find(names.begin(), names.end(), name) - names.begin());
    };
    cols = {at("status"), at("run_rows")};
  }
  for (size_t i = 0; i < body; ++i) t.header += lines[i];
  std::vector<size_t> declared;  // per group: the rows its run has
  for (size_t i = body; i < lines.size(); ++i) {
    RowInfo row;
    std::string_view line = lines[i].substr(0, lines[i].size() - 1);
    if (!parse_row(line, t.format, cols, row)) {
      why = fmt::format("line {} is not a row of the table", i + 1);
      return std::nullopt;
    }
    if (t.groups.empty() || t.groups.back().run != row.run) {
      if (!t.groups.empty() && t.groups.back().rows != declared.back()) {
        why = fmt::format("run {} before line {} has {} of its {} rows", t.groups.back().run, i + 1,
                          t.groups.back().rows, declared.back());
        return std::nullopt;
      }
      t.groups.push_back({row.run, {}, false, 0});
      declared.push_back(row.run_rows);
    }
    RunGroup& g = t.groups.back();
    g.text += lines[i];
    g.failed = g.failed || row.failed;
    ++g.rows;
  }
  // A write cut short (a kill, a full disk, a file-size limit, a torn last line) can only have
  // cut the last run: it has fewer rows than its rows say. Drop it; it will be run again.
  if (!t.groups.empty() && t.groups.back().rows != declared.back()) {
    t.groups.pop_back();
    t.dropped = 1;
  }
  t.complete_bytes = t.header.size();
  for (const auto& g : t.groups) t.complete_bytes += g.text.size();
  return t;
}

}  // namespace sinew::cli::batch
