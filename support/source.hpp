// Source files, byte spans and line/column lookup. Files are read once; carets are drawn
// from the in-memory buffer.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sinew::support {

/// Dense id of a file held by a SourceManager; invalid() for "no file".
struct FileId {
  int32_t value = -1;
  bool valid() const { return value >= 0; }
  friend bool operator==(FileId, FileId) = default;
};

/// A half-open byte range [begin, end) in one file.
struct Span {
  FileId file;
  uint32_t begin = 0;
  uint32_t end = 0;
  bool valid() const { return file.valid(); }
  friend bool operator==(const Span&, const Span&) = default;
};

/// 1-based line and column (columns count Unicode code points).
struct LineCol {
  uint32_t line = 1;
  uint32_t column = 1;
};

class SourceFile {
 public:
  SourceFile(std::string path, std::string text);
  const std::string& path() const { return path_; }
  std::string_view text() const { return text_; }
  LineCol line_col(uint32_t offset) const;
  /// The text of 1-based line `line`, without its newline.
  std::string_view line_text(uint32_t line) const;
  uint32_t line_count() const { return static_cast<uint32_t>(line_starts_.size()); }
  /// The file on disk began with a UTF-8 byte-order mark (dropped from text()).
  bool had_bom() const { return had_bom_; }
  void set_had_bom() { had_bom_ = true; }

 private:
  bool had_bom_ = false;
  std::string path_;
  std::string text_;
  std::vector<uint32_t> line_starts_;
};

/// Why a file could not be loaded (reported by the caller as a diagnostic).
enum class LoadError { none, not_found, is_directory, unreadable, too_large };

class SourceManager {
 public:
  /// Largest file accepted (offsets are 32-bit; a 50 MB netlist takes ~3 GB to compile, and a
  /// 2 GB file was read whole before failing): a regular file larger is refused by its size
  /// before it is read, a pipe once this much has been read.
  static constexpr uint64_t kMaxFileBytes = uint64_t{256} << 20;

  /// The name of the file read from standard input.
  static constexpr std::string_view kStdinName = "<stdin>";

  /// Reads `path` once (`-`: standard input, named kStdinName); a second call with the same
  /// path returns the same id. Any readable path works (a pipe, /dev/stdin, `<(...)`); a
  /// leading UTF-8 byte-order mark is dropped.
  FileId load(const std::string& path, LoadError* error);
  /// errno of the last load() that failed with `unreadable` (0 when unknown).
  int last_load_errno() const { return last_errno_; }
  /// Adds an in-memory buffer (tests, `--set` values, stdin).
  FileId add(std::string path, std::string text);
  const SourceFile& file(FileId id) const { return *files_.at(static_cast<size_t>(id.value)); }
  std::optional<FileId> find(const std::string& path) const;
  size_t size() const { return files_.size(); }

 private:
  std::vector<std::unique_ptr<SourceFile>> files_;
  int last_errno_ = 0;
};

/// Number of Unicode code points in `s` (invalid UTF-8 bytes count one each).
uint32_t count_code_points(std::string_view s);

}  // namespace sinew::support
