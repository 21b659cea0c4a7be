// Text tables and CSV cells shared by the result renderers (results.cpp, arms.cpp).
#pragma once
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace sinew::cli {

// Fixed 3 decimals for tables; "-" for a missing or non-finite number, never "-0.000".
inline std::string fixed(double v) {
  if (!std::isfinite(v)) return "-";
  if (std::abs(v) < 0.0005) v = 0;
  return fmt::format("{:.3f}", v);
}

// A column-aligned block: left-aligned text columns, right-aligned numeric ones.
class Table {
 public:
  Table(std::vector<std::string> header, std::vector<bool> numeric) : numeric_(std::move(numeric)) {
    rows_.push_back(std::move(header));
  }
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }

  std::string str() const {
    std::vector<size_t> width(numeric_.size(), 0);
    for (const auto& r : rows_)
      for (size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
    std::string out;
    for (const auto& r : rows_) {
      std::string line;
      for (size_t c = 0; c < r.size(); ++c) {
        if (c) line += "  ";
        line += numeric_[c] ? fmt::format("{:>{}}", r[c], width[c])
                            : fmt::format("{:<{}}", r[c], width[c]);
      }
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out += line + '\n';
    }
    return out;
  }

 private:
  std::vector<bool> numeric_;
  std::vector<std::vector<std::string>> rows_;
};

// CSV: numbers in shortest round-trip form (empty if non-finite), text quoted when needed.
// Shortest round-trip digits; a negative zero (a mirrored coordinate) is written 0.
inline std::string csv_num(double v) {
  if (v == 0) v = 0.0;  // -0.0 == 0: drops the sign
  return std::isfinite(v) ? fmt::format("{}", v) : std::string();
}
inline std::string csv_text(std::string_view s) {
  if (s.find_first_of(",\"\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

}  // namespace sinew::cli
