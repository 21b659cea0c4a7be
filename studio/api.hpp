// The studio's JSON API, independent of HTTP: each call takes a request body and returns a
// status and a JSON body. The documents inside are the CLI's (docs/cli.md): diagnostics as
// `--diagnostics-format json`, results as `sinew run --format json`, the IR as
// `sinew ir --format json`; the API only wraps them, it has no result format of its own.
//
//   GET  /api/files               {"files": [{"path", "writable"}]}
//   GET  /api/file?path=P         {"path", "text", "writable"}
//   POST /api/check  {path, text}                        {"diagnostics", "ir", "params"}
//   POST /api/solve  {path, text, case, solver, variants: {NAME: CHOICE}, sets: {NAME: "VALUE"}}
//                                              {"result", "diagnostics", "ir", "params"}
//   POST /api/move   {path, text, node, position_mm: [x, y, z], variants, sets}
//                                              {"edits": [{line/column span, replacement, param}],
//                                              "refusal"}
//   POST /api/save   {path, text}                        {"saved": PATH}
#pragma once
#include <string>

#include "studio/files.hpp"

namespace sinew::studio {

struct Reply {
  int status = 200;
  std::string body;  ///< JSON
};

class Api {
 public:
  explicit Api(FileSet& files) : files_(files) {}

  Reply list_files() const;
  Reply file(const std::string& path) const;
  /// `sinew check` of the text as the given file (engine::check_document).
  Reply check(const std::string& request) const;
  /// `sinew run --format json --case CASE` of the text, with --variant and --set.
  Reply solve(const std::string& request) const;
  /// The text edits that give a node a new start position (studio/move.hpp): the literal of
  /// its statement or the param default it names; a refusal with the reason otherwise.
  Reply move(const std::string& request) const;
  /// Writes the text to a given file, whole or not at all (temporary file, then rename).
  Reply save(const std::string& request) const;

 private:
  FileSet& files_;
};

/// {"error": message} with `status`.
Reply error_reply(int status, const std::string& message);
/// 400: the request body is not a JSON object, or nests too deep (support/json_depth.hpp).
Reply not_an_object();

}  // namespace sinew::studio
