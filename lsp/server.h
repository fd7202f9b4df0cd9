// `hpn lsp`: a Language Server Protocol server for .hpn (and .pddl) files
// over a byte stream (stdio). It keeps the open documents, compiles each as
// `hpn lint` does — a domain alone with its imports, a problem with the
// domain its `for NAME` names (among the open documents, beside it, then in
// the workspace folders) — and answers from the diagnostics and the symbol
// index (lsp/index.h): diagnostics, hover, definition, references, symbols,
// completion, signature help, rename, formatting, semantic tokens, quick
// fixes and folding. docs/editors.md lists what each request returns.
#pragma once
#include <istream>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "lsp/index.h"
#include "lsp/protocol.h"

namespace hpn::lsp {

class Server {
 public:
  Server(std::string stdlib_dir, std::ostream& out);
  ~Server();
  // Handles one message body. Returns false once `exit` arrived.
  bool handle(const std::string& body);
  // The process's exit code after `exit`: 0 after `shutdown`, else 1.
  int exit_code() const { return shutdown_ ? 0 : 1; }

 private:
  struct Document {
    std::string uri, path, text;
    int64_t version = 0;
  };
  // One compilation of a document: the unit it belongs to, indexed.
  struct Analysis {
    std::unique_ptr<frontend::Compilation> compilation;
    std::unique_ptr<Index> index_;
    // Built on the first request that needs it: diagnostics alone do not.
    Index* index() {
      if (!index_) index_ = std::make_unique<Index>(*compilation);
      return index_.get();
    }
    std::string domain, problem;  // the unit's files (problem empty: a domain alone)
    std::string domain_name;      // a problem's `for NAME`
  };

  json dispatch(const std::string& method, const json& params, bool* handled);
  json initialize(const json& params);
  void did_close(const json& params);
  void reply(const json& id, const json& result);
  void reply_error(const json& id, int code, const std::string& message);
  void notify(const std::string& method, const json& params);

  void open(const std::string& uri, const std::string& text, int64_t version);
  void publish_all();
  json diagnostics_for(const Document& d);
  Analysis& analysis(const std::string& path);  // cached until the next change
  std::unique_ptr<Analysis> analyze(const std::string& path);
  std::string find_domain(const std::string& problem_path, const std::string& text, std::string* name);
  // Analyses of the files that may mention what `a` declares: the unit itself,
  // and the problems (open, or beside the domain on disk) of its domain.
  std::vector<Analysis*> related(Analysis& a);
  const Document* doc(const json& params);  // params.textDocument.uri
  // Where a request points: its open document, the document's analysis and
  // file in it, and the offset and name occurrence of params.position
  // (occurrence null when it is on no name).
  struct At {
    const Document* doc = nullptr;
    Analysis* analysis = nullptr;
    uint32_t file = 0;
    const frontend::SourceFile* source = nullptr;
    uint32_t offset = 0;
    const Occurrence* occurrence = nullptr;
  };
  // False when the document is not open or not indexed (a PDDL file).
  bool at(const json& params, At* out);
  std::string text_of(const std::string& path);  // the open text, else the disk's

  json hover(const json& params);
  json definition(const json& params);
  json references(const json& params);
  json document_symbols(const json& params);
  json workspace_symbols(const json& params);
  json completion(const json& params);
  json signature_help(const json& params);
  json prepare_rename(const json& params);
  json rename(const json& params);
  json formatting(const json& params);
  json semantic_tokens(const json& params);
  json code_actions(const json& params);
  json folding_ranges(const json& params);

  std::string stdlib_dir_;
  std::ostream& out_;
  std::map<std::string, Document> docs_;  // by normal path
  std::vector<std::string> folders_;      // workspace folders, as paths
  std::map<std::string, std::unique_ptr<Analysis>> cache_;
  std::map<std::string, std::unique_ptr<Analysis>> extra_;  // problems on disk, for references
  std::shared_ptr<frontend::SourceManager::Overlay> overlay_;
  bool initialized_ = false, shutdown_ = false;
};

// Reads messages from `in` until `exit` or the end of the stream, answering
// on `out`. Returns the exit code.
int run_server(std::istream& in, std::ostream& out, const std::string& stdlib_dir);

}  // namespace hpn::lsp
