// The base protocol of LSP: messages framed by `Content-Length: N` headers, a blank line, and
// N bytes of JSON. The reader never allocates more than the limit: a longer message is
// refused and its body skipped (read and dropped in small pieces), so framing survives it.
#pragma once
#include <cstddef>
#include <istream>
#include <ostream>
#include <string>

namespace sinew::lsp {

/// Longest message body accepted (64 MiB).
inline constexpr size_t kMaxMessageBytes = size_t{64} << 20;

struct Incoming {
  enum Kind {
    message,     ///< `body` holds one message
    eof,         ///< the input ended (between messages or inside one)
    too_large,   ///< the header announced `length` > the limit; the body is skipped next
    bad_header,  ///< no usable Content-Length (`error` says why); the reader goes on after it
  } kind = eof;
  std::string body;
  size_t length = 0;
  std::string error;
};

class Reader {
 public:
  explicit Reader(std::istream& in, size_t max_bytes = kMaxMessageBytes)
      : in_(in), max_(max_bytes) {}
  Incoming next();

 private:
  Incoming header(size_t& length);
  std::istream& in_;
  size_t max_;
  size_t skip_ = 0;  ///< body bytes of a refused message still to drop
};

/// Writes one framed message and flushes.
void write_message(std::ostream& out, const std::string& body);

}  // namespace sinew::lsp
