#include "lsp/positions.hpp"

#include <algorithm>

namespace sinew::lsp {
namespace {

// Bytes of the UTF-8 sequence led by `c` (1 for a continuation or invalid byte).
size_t sequence_length(unsigned char c) {
  if (c >= 0xF0 && c <= 0xF7) return 4;
  if (c >= 0xE0) return c <= 0xEF ? 3 : 1;
  if (c >= 0xC0) return 2;
  return 1;
}

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

uint32_t utf16_length(std::string_view s) {
  uint32_t n = 0;
  for (unsigned char c : s) {
    if ((c & 0xC0) == 0x80) continue;  // continuation byte
    n += (c >= 0xF0 && c <= 0xF7) ? 2 : 1;
  }
  return n;
}

Position position_of(const support::SourceFile& file, uint32_t offset) {
  std::string_view text = file.text();
  offset = std::min<uint32_t>(offset, static_cast<uint32_t>(text.size()));
  const size_t nl = offset == 0 ? std::string_view::npos : text.rfind('\n', offset - 1);
  const size_t start = nl == std::string_view::npos ? 0 : nl + 1;
  Position p;
  p.line = file.line_col(static_cast<uint32_t>(start)).line - 1;
  p.character = utf16_length(text.substr(start, offset - start));
  return p;
}

uint32_t offset_of(std::string_view text, Position p) {
  size_t i = 0;
  for (uint32_t line = 0; line < p.line; ++line) {
    const size_t nl = text.find('\n', i);
    if (nl == std::string_view::npos) return static_cast<uint32_t>(text.size());
    i = nl + 1;
  }
  uint32_t units = 0;
  while (i < text.size() && text[i] != '\n' && text[i] != '\r') {
    const size_t len =
        std::min(sequence_length(static_cast<unsigned char>(text[i])), text.size() - i);
    const uint32_t width = len == 4 ? 2 : 1;
    if (units + width > p.character) break;
    units += width;
    i += len;
  }
  return static_cast<uint32_t>(i);
}

std::string path_of_uri(std::string_view uri) {
  constexpr std::string_view scheme = "file://";
  if (uri.substr(0, scheme.size()) != scheme) return {};
  uri.remove_prefix(scheme.size());
  if (uri.substr(0, 9) == "localhost") uri.remove_prefix(9);
  if (uri.empty() || uri[0] != '/') return {};
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out.push_back(static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2])));
      i += 2;
    } else if (uri[i] == '?' || uri[i] == '#') {
      break;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

std::string uri_of_path(std::string_view path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out = "file://";
  for (unsigned char c : path) {
    const bool alnum = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    if (alnum || c == '/' || c == '-' || c == '.' || c == '_' || c == '~') {
      out.push_back(static_cast<char>(c));
    } else {
      out.push_back('%');
      out.push_back(kHex[c >> 4]);
      out.push_back(kHex[c & 15]);
    }
  }
  return out;
}

}  // namespace sinew::lsp
