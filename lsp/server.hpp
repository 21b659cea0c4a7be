// The language server: JSON-RPC 2.0 messages of LSP 3.17, one at a time, in order. Document
// sync is full text; every open or change checks the document through the engine (the same
// compile + verify + lint as `sinew check`) and publishes its diagnostics. Requests about a
// document read the last check of it (and an index of its names built on first use).
#pragma once
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "engine/document_index.hpp"
#include "engine/documents.hpp"

namespace sinew::lsp {

using Json = nlohmann::json;

/// JSON-RPC error codes (and LSP's).
enum ErrorCode : int {
  kParseError = -32700,
  kInvalidRequest = -32600,
  kMethodNotFound = -32601,
  kInvalidParams = -32602,
  kInternalError = -32603,
  kServerNotInitialized = -32002,
  kRequestCancelled = -32800,
};

/// Thrown by a request handler: answered as an error response.
struct RpcError {
  int code;
  std::string message;
};

class Server {
 public:
  explicit Server(std::ostream& out) : out_(out) {}

  /// Handles one message body. false once `exit` was received.
  bool handle(const std::string& body);
  /// The same, for a body already parsed (discarded: not JSON).
  bool handle(Json msg);
  /// Answers request `id` with RequestCancelled instead of computing it ($/cancelRequest).
  void cancelled(const Json& id);
  /// Applies a `didChange` notification to the document's text without checking it.
  void change_unchecked(const Json& msg);
  /// An error response with a null id (a message that could not be read).
  void protocol_error(int code, const std::string& message);
  /// The ParseError for a body nested deeper than support::kMaxJsonDepth (never parsed).
  void refuse_too_deep();
  /// 0 after `shutdown`, else 1 (LSP's exit codes).
  int exit_code() const { return shutdown_ ? 0 : 1; }

 private:
  struct Analysis {
    engine::CheckedDocument checked;
    std::unique_ptr<engine::DocumentIndex> index;  ///< built on first use
    std::vector<std::string> published;            ///< URIs this check sent diagnostics to
  };
  /// The key of a document: its canonical path (engine::DocumentStore::key), so that two
  /// spellings of one file's URI (`/./`, `localhost`, %-escapes, a symlinked folder) are one
  /// document, one analysis.
  static std::string key_of(const std::string& uri);
  /// The client's URI of a file: the latest it opened the file under, else one made of it.
  std::string uri_of_key(const std::string& key) const;
  /// Checks the documents changed without a check whose checking change never came (a
  /// malformed later didChange): their last applied text is checked.
  void check_unchecked();

  void dispatch(const Json& msg);
  Json request(const std::string& method, const Json& params);
  void notification(const std::string& method, const Json& params);
  Json initialize(const Json& params);
  void did_open(const Json& params);
  void did_change(const Json& params, bool check_it = true);
  void did_close(const Json& params);
  void did_change_configuration(const Json& params);
  void set_options(const Json& options);
  /// Checks document `key` and re-checks the open documents that import it.
  void check(const std::string& key);
  void check_one(const std::string& key);
  /// Sends `a`'s diagnostics: the document's own to every URI it is open under.
  void publish(Analysis& a, const std::string& key);
  /// One diagnostic as LSP's: notes and helps with a place are relatedInformation.
  Json diagnostic(const support::Diagnostic& d, const support::SourceManager& sm) const;

  // features.cpp
  Json hover(const Json& params);
  Json definition(const Json& params);
  Json references(const Json& params);
  Json document_symbol(const Json& params);
  Json completion(const Json& params);
  Json rename(const Json& params);
  /// Throws InvalidParams when the rename's `changes` would change `uri`'s meaning (rename.cpp).
  void check_rename(const Json& changes, const std::string& uri, const std::string& old_name,
                    const std::string& new_name);
  Json formatting(const Json& params);
  Json range_formatting(const Json& params);  // format_range.cpp
  Json code_action(const Json& params);
  Json workspace_symbol(const Json& params);
  Json signature_help(const Json& params);  // signature.cpp

  /// The analysis of params.textDocument.uri; InvalidParams when it is not open.
  Analysis& analysis(const Json& params);
  engine::DocumentIndex& index(Analysis& a);
  std::vector<const engine::NameDef*> defs_here(Analysis& a, std::pair<uint32_t, uint32_t> id);
  /// The byte offset of params.position in the analysed document.
  uint32_t offset(Analysis& a, const Json& params);
  std::string uri_of(support::FileId file, const support::SourceManager& sm) const;
  Json location(support::Span span, const support::SourceManager& sm) const;
  void send(const Json& msg);

  std::ostream& out_;
  engine::DocumentStore store_;
  std::map<std::string, Analysis> analyses_;  ///< by key (key_of)
  /// key -> the client's URIs open for it, the latest opened last.
  std::map<std::string, std::vector<std::string>> uris_;
  std::set<std::string> unchecked_;  ///< keys changed without a check since (serve.cpp)
  bool initialized_ = false, shutdown_ = false;
  bool solve_ = false;             ///< also solve each checked document's cases (option "solve")
  engine::Overrides overrides_;    ///< options "set" and "variant"
  runtime::SolverOptions solver_;  ///< options "solver", "tolerance", "threshold"
};

/// Reads messages from `in` until `exit` or the end of the input; the exit code.
int serve(std::istream& in, std::ostream& out);

/// The document key (a path) of `uri`: its path for a file URI, else the URI itself.
std::string path_for_uri(const std::string& uri);

/// Whether `name` is a built-in function (`sqrt`, `atan2`, ...) or law (`hill`, ...).
bool builtin_function(std::string_view name);

/// msg[key] when msg is an object that has it, else an empty object; never a copy.
const Json& member(const Json& msg, const char* key);

/// A range of `file` from byte span [begin, end), in UTF-16 positions.
Json range_of(const support::SourceFile& file, uint32_t begin, uint32_t end);

}  // namespace sinew::lsp
