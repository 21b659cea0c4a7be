#include "lsp/transport.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>

namespace sinew::lsp {
namespace {

constexpr size_t kMaxHeaderLine = 4096;
constexpr int kMaxHeaderLines = 32;

// One header line without its CR LF; false at the end of the input or on an overlong line.
bool read_line(std::istream& in, std::string& line, bool& eof) {
  line.clear();
  for (;;) {
    const int c = in.get();
    if (c == std::char_traits<char>::eof()) {
      eof = true;
      return false;
    }
    if (c == '\n') break;
    if (line.size() >= kMaxHeaderLine) return false;
    line.push_back(static_cast<char>(c));
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

bool iequals_prefix(const std::string& s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (size_t i = 0; i < prefix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[i])) != prefix[i]) return false;
  return true;
}

}  // namespace

Incoming Reader::header(size_t& length) {
  Incoming out;
  bool have_length = false, eof = false;
  std::string line;
  for (int n = 0;; ++n) {
    if (!read_line(in_, line, eof)) {
      if (eof) return out;  // kind eof
      out.kind = Incoming::bad_header;
      out.error = "a header line longer than 4096 bytes";
      in_.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
      return out;
    }
    if (line.empty()) {
      if (n == 0) continue;  // stray blank lines between messages
      break;
    }
    if (n >= kMaxHeaderLines) {
      out.kind = Incoming::bad_header;
      out.error = "more than 32 header lines";
      return out;
    }
    if (!iequals_prefix(line, "content-length:")) continue;  // Content-Type and others
    size_t i = 15;
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const char* first = line.data() + i;
    const char* last = line.data() + line.size();
    auto [ptr, ec] = std::from_chars(first, last, length);
    have_length = ec == std::errc() && ptr == last && first != last;
    if (!have_length && ec == std::errc::result_out_of_range) {
      length = std::numeric_limits<size_t>::max();
      have_length = true;
    }
  }
  if (!have_length) {
    out.kind = Incoming::bad_header;
    out.error = "no valid Content-Length header";
    return out;
  }
  out.kind = Incoming::message;
  return out;
}

Incoming Reader::next() {
  if (skip_ > 0) {  // the body of a refused message, dropped without keeping it
    in_.ignore(static_cast<std::streamsize>(
        std::min<size_t>(skip_, std::numeric_limits<std::streamsize>::max())));
    const bool short_read = static_cast<size_t>(in_.gcount()) < skip_;
    skip_ = 0;
    if (short_read) return Incoming{};
  }
  size_t length = 0;
  Incoming out = header(length);
  if (out.kind != Incoming::message) return out;
  out.length = length;
  if (length > max_) {
    out.kind = Incoming::too_large;
    skip_ = length;
    return out;
  }
  // Grown as the bytes arrive: a header's claim alone allocates nothing.
  char chunk[1 << 16];
  while (out.body.size() < length) {
    const size_t want = std::min(sizeof chunk, length - out.body.size());
    in_.read(chunk, static_cast<std::streamsize>(want));
    const auto got = static_cast<size_t>(in_.gcount());
    out.body.append(chunk, got);
    if (got < want) return Incoming{};  // ended mid-message
  }
  return out;
}

void write_message(std::ostream& out, const std::string& body) {
  out << "Content-Length: " << body.size() << "\r\n\r\n" << body;
  out.flush();
}

}  // namespace sinew::lsp
