#include "support/source.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <system_error>

#include "support/utf8.hpp"

namespace sinew::support {

SourceFile::SourceFile(std::string path, std::string text)
    : path_(std::move(path)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (uint32_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
}

LineCol SourceFile::line_col(uint32_t offset) const {
  if (offset > text_.size()) offset = static_cast<uint32_t>(text_.size());
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  auto line = static_cast<uint32_t>(it - line_starts_.begin());
  uint32_t start = line_starts_[line - 1];
  auto col = count_code_points(std::string_view(text_).substr(start, offset - start)) + 1;
  return {line, col};
}

std::string_view SourceFile::line_text(uint32_t line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  uint32_t start = line_starts_[line - 1];
  uint32_t end =
      line < line_starts_.size() ? line_starts_[line] : static_cast<uint32_t>(text_.size());
  std::string_view s = std::string_view(text_).substr(start, end - start);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

namespace {
constexpr std::string_view kBom = "\xEF\xBB\xBF";

/// Reads all of `fd` into `text` with read(2), so that pipes, FIFOs, /dev/stdin and process
/// substitution work like files, and a read error is an error, never an early end of file.
LoadError read_all(int fd, std::string& text, int* error_number) {
  struct stat st {};
  if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    if (static_cast<uint64_t>(st.st_size) > SourceManager::kMaxFileBytes)
      return LoadError::too_large;
    text.reserve(static_cast<size_t>(st.st_size));
  }
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) return LoadError::none;
    if (n < 0) {
      if (errno == EINTR) continue;
      *error_number = errno;
      return LoadError::unreadable;
    }
    text.append(buffer, static_cast<size_t>(n));
    if (text.size() > SourceManager::kMaxFileBytes) return LoadError::too_large;
  }
}
}  // namespace

FileId SourceManager::load(const std::string& path, LoadError* error) {
  *error = LoadError::none;
  last_errno_ = 0;
  const bool stdin_path = path == "-";
  const std::string name = stdin_path ? std::string(kStdinName) : path;
  if (auto id = find(name)) return *id;
  std::string text;
  if (stdin_path) {
    *error = read_all(STDIN_FILENO, text, &last_errno_);
  } else {
    std::error_code ec;
    auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) {
      *error = LoadError::not_found;
      return {};
    }
    if (std::filesystem::is_directory(status)) {
      *error = LoadError::is_directory;
      return {};
    }
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
      last_errno_ = errno;
      *error = LoadError::unreadable;
      return {};
    }
    *error = read_all(fd, text, &last_errno_);
    ::close(fd);
  }
  if (*error != LoadError::none) return {};
  // A UTF-8 byte-order mark (some Windows editors write one) is not part of the text.
  const bool bom = std::string_view(text).substr(0, kBom.size()) == kBom;
  if (bom) text.erase(0, kBom.size());
  FileId id = add(name, std::move(text));
  if (bom) files_.back()->set_had_bom();
  return id;
}

FileId SourceManager::add(std::string path, std::string text) {
  files_.push_back(std::make_unique<SourceFile>(std::move(path), std::move(text)));
  return FileId{static_cast<int32_t>(files_.size() - 1)};
}

std::optional<FileId> SourceManager::find(const std::string& path) const {
  for (size_t i = 0; i < files_.size(); ++i)
    if (files_[i]->path() == path) return FileId{static_cast<int32_t>(i)};
  return std::nullopt;
}

uint32_t count_code_points(std::string_view s) {
  // As the renderers show the text (support/utf8.hpp's valid_utf8): a valid sequence is one
  // code point, and so is each byte that is not part of one (it is shown as U+FFFD).
  uint32_t n = 0;
  for (size_t i = 0; i < s.size(); ++n) {
    if (static_cast<unsigned char>(s[i]) < 0x80) {
      ++i;
      continue;
    }
    const size_t len = utf8_length(s, i);
    i += len == 0 ? 1 : len;
  }
  return n;
}

}  // namespace sinew::support
