// A small streaming JSON writer: escaping, nesting and commas, nothing else. Doubles are
// written in fmt's shortest round-trip form; non-finite doubles become null (JSON has no NaN).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sinew::support {

class JsonWriter {
 public:
  explicit JsonWriter(bool pretty = true) : pretty_(pretty) {}

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(const std::string& s) { return value(std::string_view(s)); }
  JsonWriter& value(double d);
  JsonWriter& value(int64_t i);
  JsonWriter& value(int i) { return value(static_cast<int64_t>(i)); }
  JsonWriter& value(size_t i) { return value(static_cast<int64_t>(i)); }
  JsonWriter& value(uint32_t i) { return value(static_cast<int64_t>(i)); }
  JsonWriter& value(bool b);
  JsonWriter& null();
  /// Inserts pre-rendered JSON text as one value.
  JsonWriter& raw(std::string_view json);

  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    key(k);
    return value(v);
  }

  const std::string& str() const { return out_; }
  std::string take() { return std::move(out_); }

 private:
  void before_value();
  void newline();
  struct Level {
    bool array;
    bool empty;
  };
  std::string out_;
  std::vector<Level> stack_;
  bool pretty_;
  bool after_key_ = false;
};

std::string json_escape(std::string_view s);

}  // namespace sinew::support
