// The language server's documents, analyses and message loop (see server.h);
// the requests' answers are in requests.cc.
#include "lsp/server.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "frontend/lint.h"
#include "frontend/pddl.h"

namespace hpn::lsp {

namespace fs = std::filesystem;

namespace {

// `domain NAME` or `problem NAME for DOMAIN` from the first tokens of a text.
struct Header {
  frontend::FileKind kind = frontend::FileKind::kUnknown;
  std::string name, domain;
};

Header header_of(const std::string& text) {
  Header h;
  if (frontend::pddl::looks_like_pddl(text)) return h;
  frontend::SourceManager sm;
  uint32_t f = sm.add("header", text.substr(0, std::min<size_t>(text.size(), 4096)));
  frontend::DiagEngine scratch;
  auto toks = frontend::lex(sm, f, scratch);
  if (toks.size() >= 2 && toks[0].kind == frontend::Tok::kDomain && toks[1].kind == frontend::Tok::kIdent) {
    h.kind = frontend::FileKind::kDomain;
    h.name = toks[1].text;
  } else if (toks.size() >= 4 && toks[0].kind == frontend::Tok::kProblem &&
             toks[2].kind == frontend::Tok::kFor) {
    h.kind = frontend::FileKind::kProblem;
    h.name = toks[1].text;
    h.domain = toks[3].text;
  }
  return h;
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

Server::Server(std::string stdlib_dir, std::ostream& out)
    : stdlib_dir_(std::move(stdlib_dir)),
      out_(out),
      overlay_(std::make_shared<frontend::SourceManager::Overlay>()) {}

Server::~Server() = default;

void Server::reply(const json& id, const json& result) {
  write_message(out_, {{"jsonrpc", "2.0"}, {"id", id}, {"result", result}});
}

void Server::reply_error(const json& id, int code, const std::string& message) {
  write_message(out_, {{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}});
}

void Server::notify(const std::string& method, const json& params) {
  write_message(out_, {{"jsonrpc", "2.0"}, {"method", method}, {"params", params}});
}

bool Server::handle(const std::string& body) {
  json msg = json::parse(body, nullptr, false);
  if (msg.is_discarded()) {
    reply_error(nullptr, kParseError, "the message is not JSON");
    return true;
  }
  if (!msg.is_object() || !msg.contains("method") || !msg["method"].is_string()) {
    if (msg.is_object() && msg.contains("id") && !msg.contains("result") && !msg.contains("error"))
      reply_error(msg["id"], kInvalidRequest, "a request needs a method");
    return true;  // responses to our own requests, or garbage without an id: nothing to answer
  }
  const std::string method = msg["method"];
  const bool request = msg.contains("id");
  const json id = request ? msg["id"] : json();
  const json params = msg.contains("params") ? msg["params"] : json::object();
  if (method == "exit") return false;
  if (!initialized_ && method != "initialize") {
    if (request) reply_error(id, kServerNotInitialized, "the server is not initialized");
    return true;
  }
  if (shutdown_ && request) {
    reply_error(id, kInvalidRequest, "the server is shut down");
    return true;
  }
  try {
    bool handled = true;
    json result = dispatch(method, params, &handled);
    if (!request) return true;
    if (!handled)
      reply_error(id, kMethodNotFound, "unsupported method '" + method + "'");
    else
      reply(id, result);
  } catch (const std::exception& e) {
    if (request) reply_error(id, kInternalError, std::string("internal error: ") + e.what());
  }
  return true;
}

// The client's folders, and what this server can do.
json Server::initialize(const json& params) {
  initialized_ = true;
  if (params.contains("workspaceFolders") && params["workspaceFolders"].is_array()) {
    for (const auto& f : params["workspaceFolders"]) {
      if (f.is_object() && f.contains("uri") && f["uri"].is_string())
        folders_.push_back(uri_to_path(f["uri"]));
    }
  } else if (params.contains("rootUri") && params["rootUri"].is_string()) {
    folders_.push_back(uri_to_path(params["rootUri"]));
  }
  json legend = {{"tokenTypes",
                  {"keyword", "type", "function", "variable", "parameter", "property", "enumMember",
                   "comment", "string", "number", "namespace", "macro"}},
                 {"tokenModifiers", {"declaration", "defaultLibrary"}}};
  return {{"capabilities",
           {{"textDocumentSync", {{"openClose", true}, {"change", 1}, {"save", {{"includeText", false}}}}},
            {"hoverProvider", true},
            {"definitionProvider", true},
            {"referencesProvider", true},
            {"documentSymbolProvider", true},
            {"workspaceSymbolProvider", true},
            {"completionProvider", {{"triggerCharacters", {"(", ",", " ", ":"}}}},
            {"signatureHelpProvider", {{"triggerCharacters", {"(", ","}}}},
            {"renameProvider", {{"prepareProvider", true}}},
            {"documentFormattingProvider", true},
            {"semanticTokensProvider", {{"legend", legend}, {"full", true}}},
            {"codeActionProvider", {{"codeActionKinds", {"quickfix"}}}},
            {"foldingRangeProvider", true}}},
          {"serverInfo", {{"name", "hpn"}}}};
}

// A closed document: its overlay goes, its diagnostics are cleared, the rest are published again.
void Server::did_close(const json& params) {
  const json& td = params.value("textDocument", json::object());
  if (td.contains("uri") && td["uri"].is_string()) {
    std::string path = uri_to_path(td["uri"]);
    docs_.erase(path);
    overlay_ = std::make_shared<frontend::SourceManager::Overlay>(*overlay_);
    overlay_->erase(path);
    cache_.clear();
    extra_.clear();
    notify("textDocument/publishDiagnostics", {{"uri", td["uri"]}, {"diagnostics", json::array()}});
    publish_all();
  }
}

json Server::dispatch(const std::string& method, const json& params, bool* handled) {
  if (method == "initialize") return initialize(params);
  if (method == "initialized" || method == "$/cancelRequest" || method == "$/setTrace" ||
      method == "workspace/didChangeConfiguration" || method == "workspace/didChangeWatchedFiles")
    return nullptr;
  if (method == "shutdown") {
    shutdown_ = true;
    return nullptr;
  }
  if (method == "textDocument/didOpen") {
    const json& td = params.value("textDocument", json::object());
    if (td.contains("uri") && td["uri"].is_string() && td.contains("text") && td["text"].is_string())
      open(td["uri"], td["text"], td.value("version", 0));
    return nullptr;
  }
  if (method == "textDocument/didChange") {
    const json& td = params.value("textDocument", json::object());
    const json& changes = params.value("contentChanges", json::array());
    if (td.contains("uri") && td["uri"].is_string() && changes.is_array() && !changes.empty() &&
        changes.back().is_object() && changes.back().contains("text") && changes.back()["text"].is_string())
      open(td["uri"], changes.back()["text"], td.value("version", 0));
    return nullptr;
  }
  if (method == "textDocument/didClose") {
    did_close(params);
    return nullptr;
  }
  if (method == "textDocument/didSave") return nullptr;
  if (method == "textDocument/hover") return hover(params);
  if (method == "textDocument/definition") return definition(params);
  if (method == "textDocument/references") return references(params);
  if (method == "textDocument/documentSymbol") return document_symbols(params);
  if (method == "workspace/symbol") return workspace_symbols(params);
  if (method == "textDocument/completion") return completion(params);
  if (method == "textDocument/signatureHelp") return signature_help(params);
  if (method == "textDocument/prepareRename") return prepare_rename(params);
  if (method == "textDocument/rename") return rename(params);
  if (method == "textDocument/formatting") return formatting(params);
  if (method == "textDocument/semanticTokens/full") return semantic_tokens(params);
  if (method == "textDocument/codeAction") return code_actions(params);
  if (method == "textDocument/foldingRange") return folding_ranges(params);
  *handled = false;
  return nullptr;
}

void Server::open(const std::string& uri, const std::string& text, int64_t version) {
  std::string path = uri_to_path(uri);
  docs_[path] = Document{uri, path, text, version};
  overlay_ = std::make_shared<frontend::SourceManager::Overlay>(*overlay_);
  (*overlay_)[path] = text;
  cache_.clear();
  extra_.clear();
  publish_all();
}

void Server::publish_all() {
  for (const auto& [path, d] : docs_) {
    json p = {{"uri", d.uri}, {"diagnostics", diagnostics_for(d)}};
    if (d.version) p["version"] = d.version;
    notify("textDocument/publishDiagnostics", p);
  }
}

std::string Server::text_of(const std::string& path) {
  auto it = docs_.find(normal_path(path));
  return it != docs_.end() ? it->second.text : read_file(path);
}

std::string Server::find_domain(const std::string& problem_path, const std::string& text, std::string* name) {
  if (frontend::pddl::looks_like_pddl(text))
    return frontend::Compilation::find_domain_for(problem_path, "", name);
  Header h = header_of(text);
  *name = h.domain;
  if (h.domain.empty()) return "";
  for (const auto& [path, d] : docs_) {
    Header dh = header_of(d.text);
    if (dh.kind == frontend::FileKind::kDomain && dh.name == h.domain) return path;
  }
  fs::path dir = fs::path(problem_path).parent_path();
  for (const fs::path& p : {dir / (h.domain + ".hpn"), dir / "domain.hpn"}) {
    if (is_file(p) && header_of(read_file(p.string())).name == h.domain) return normal_path(p.string());
  }
  if (is_file(dir / "domain.hpn")) return normal_path((dir / "domain.hpn").string());
  // The workspace folders, a bounded walk.
  size_t seen = 0;
  for (const auto& folder : folders_) {
    std::error_code ec;
    for (fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end;
         it != end && seen < 5000; it.increment(ec)) {
      if (ec) break;
      ++seen;
      if (it->path().extension() != ".hpn" || !is_file(it->path())) continue;
      Header dh = header_of(read_file(it->path().string()));
      if (dh.kind == frontend::FileKind::kDomain && dh.name == h.domain)
        return normal_path(it->path().string());
    }
  }
  return "";
}

std::unique_ptr<Server::Analysis> Server::analyze(const std::string& path) {
  auto a = std::make_unique<Analysis>();
  a->compilation = std::make_unique<frontend::Compilation>(stdlib_dir_);
  frontend::Compilation& c = *a->compilation;
  c.sources().set_overlay(overlay_);
  std::string text = text_of(path);
  bool problem = frontend::sniff_kind_text(text) == frontend::FileKind::kProblem;
  if (problem) {
    a->problem = path;
    a->domain = find_domain(path, text, &a->domain_name);
    if (a->domain.empty()) {
      uint32_t f = 0;
      std::string err;
      if (!c.sources().load(path, &f, &err)) f = c.sources().add(path, text);
      c.diags().report(frontend::DiagKind::NoDomain, ir::SourceLoc::make(f, 0, 7),
                       {path, a->domain_name.empty() ? "domain.hpn" : a->domain_name + ".hpn or domain.hpn"});
    } else if (c.compile(a->domain, a->problem)) {
      frontend::lint_module(c.module(), c.diags());
    }
  } else {
    a->domain = path;
    if (c.compile(path, "")) frontend::lint_module(c.module(), c.diags());
  }
  c.diags().sort();
  return a;
}

Server::Analysis& Server::analysis(const std::string& path) {
  auto it = cache_.find(path);
  if (it == cache_.end()) it = cache_.emplace(path, analyze(path)).first;
  return *it->second;
}

json Server::diagnostics_for(const Document& d) {
  Analysis& a = analysis(d.path);
  const frontend::SourceManager& sm = a.compilation->sources();
  json out = json::array();
  std::set<std::string> seen;
  for (const auto& diag : a.compilation->diags().diagnostics()) {
    if (diag.loc.is_nowhere() || diag.loc.file >= sm.size()) continue;
    const frontend::SourceFile& f = sm.file(diag.loc.file);
    if (normal_path(f.path) != d.path) continue;
    const frontend::DiagInfo& info = frontend::diag_info(diag.kind);
    json r = range_json(f, diag.loc.offset, diag.loc.length);
    json item = {{"range", r},
                 {"severity", diag.severity == frontend::Severity::Error ? 1 : 2},
                 {"code", info.code},
                 {"source", "hpn"},
                 {"message", diag.message}};
    // "first declared here" for a duplicate: the declaration that won.
    if (diag.kind == frontend::DiagKind::Duplicate || diag.kind == frontend::DiagKind::DuplicateOperator) {
      const Occurrence* o = a.index()->occurrence_at(d.path, diag.loc.offset);
      if (o && o->symbol >= 0) {
        const Symbol& dup = a.index()->symbols()[static_cast<size_t>(o->symbol)];
        int first = dup.kind == SymKind::kOperator ? a.index()->operator_named(dup.name)
                                                   : a.index()->global(dup.name);
        if (first >= 0 && first != o->symbol &&
            !a.index()->symbols()[static_cast<size_t>(first)].path.empty()) {
          const Symbol& s = a.index()->symbols()[static_cast<size_t>(first)];
          item["relatedInformation"] = {
              {{"location",
                {{"uri", path_to_uri(s.path)}, {"range", range_json(sm.file(s.file), s.offset, s.length)}}},
               {"message", "first declared here"}}};
        }
      }
    }
    std::string key = r.dump() + info.code + diag.message;
    if (seen.insert(key).second) out.push_back(item);
  }
  return out;
}

const Server::Document* Server::doc(const json& params) {
  if (!params.is_object() || !params.contains("textDocument") || !params["textDocument"].is_object())
    return nullptr;
  const json& td = params["textDocument"];
  if (!td.contains("uri") || !td["uri"].is_string()) return nullptr;
  auto it = docs_.find(uri_to_path(td["uri"]));
  return it == docs_.end() ? nullptr : &it->second;
}

bool Server::at(const json& params, At* out) {
  out->doc = doc(params);
  if (!out->doc) return false;
  out->analysis = &analysis(out->doc->path);
  int f = out->analysis->index()->file_of(out->doc->path);
  if (f < 0) return false;
  out->file = static_cast<uint32_t>(f);
  out->source = &out->analysis->compilation->sources().file(out->file);
  json p = params.contains("position") ? params["position"] : json::object();
  out->offset = offset_of(*out->source, position_from(p));
  out->occurrence = out->analysis->index()->occurrence_at(out->doc->path, out->offset);
  return true;
}

std::vector<Server::Analysis*> Server::related(Analysis& a) {
  std::vector<Analysis*> out{&a};
  std::string domain = a.domain;
  if (domain.empty()) return out;
  // The domain's own analysis, when `a` is a problem's.
  if (!a.problem.empty()) {
    if (docs_.count(domain))
      out.push_back(&analysis(domain));
    else {
      auto& e = extra_[domain];
      if (!e) e = analyze(domain);
      out.push_back(e.get());
    }
  }
  // Every problem of the domain: open ones, and those beside the domain on disk.
  std::set<std::string> problems;
  for (const auto& [path, d] : docs_) problems.insert(path);
  std::error_code ec;
  for (fs::directory_iterator it(fs::path(domain).parent_path(), ec), end; !ec && it != end;
       it.increment(ec)) {
    if (it->path().extension() == ".hpn" && is_file(it->path()))
      problems.insert(normal_path(it->path().string()));
  }
  for (const auto& p : problems) {
    if (p == a.problem || p == domain) continue;
    std::string text = text_of(p);
    Header h = header_of(text);
    if (h.kind != frontend::FileKind::kProblem) continue;
    std::string name;
    if (find_domain(p, text, &name) != domain) continue;
    if (docs_.count(p)) {
      out.push_back(&analysis(p));
    } else {
      auto& e = extra_[p];
      if (!e) e = analyze(p);
      out.push_back(e.get());
    }
  }
  return out;
}

int run_server(std::istream& in, std::ostream& out, const std::string& stdlib_dir) {
  Server s(stdlib_dir, out);
  for (;;) {
    std::string error;
    std::optional<std::string> body = read_message(in, &error);
    if (!body) return 1;  // the stream ended without `exit`
    if (!error.empty()) {
      write_message(
          out, {{"jsonrpc", "2.0"}, {"id", nullptr}, {"error", {{"code", kParseError}, {"message", error}}}});
      continue;
    }
    if (!s.handle(*body)) return s.exit_code();
  }
}

}  // namespace hpn::lsp
