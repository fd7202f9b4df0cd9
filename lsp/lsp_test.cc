// Unit tests of the language server's parts: framing, URIs, UTF-16
// positions, the symbol index, and the server's answers to a session.
#include <gtest/gtest.h>

#include <sstream>

#include "lsp/index.h"
#include "lsp/protocol.h"
#include "lsp/server.h"

namespace hpn::lsp {
namespace {

TEST(Protocol, FramesAndSkipsBadHeaders) {
  std::istringstream in(
      "Content-Type: x\r\n\r\n"  // no Content-Length: skipped with an error
      "Content-Length: 2\r\n\r\n{}"
      "content-length: 7\r\n\r\n[1,2,3]");
  std::string error;
  auto a = read_message(in, &error);
  ASSERT_TRUE(a);
  EXPECT_FALSE(error.empty());
  auto b = read_message(in, &error);
  ASSERT_TRUE(b);
  EXPECT_EQ(*b, "{}");
  EXPECT_TRUE(error.empty());
  auto c = read_message(in, &error);
  ASSERT_TRUE(c);
  EXPECT_EQ(*c, "[1,2,3]");
  EXPECT_FALSE(read_message(in, &error));  // the end
}

TEST(Protocol, OversizedBodiesAreDropped) {
  std::istringstream in("Content-Length: 10\r\n\r\n0123456789Content-Length: 1\r\n\r\n7");
  std::string error;
  auto a = read_message(in, &error, 4);
  ASSERT_TRUE(a);
  EXPECT_NE(error.find("over the limit"), std::string::npos);
  auto b = read_message(in, &error, 4);
  ASSERT_TRUE(b);
  EXPECT_EQ(*b, "7");
}

TEST(Protocol, UrisRoundTrip) {
  EXPECT_EQ(uri_to_path("file:///tmp/a%20b/c.hpn"), "/tmp/a b/c.hpn");
  EXPECT_EQ(path_to_uri("/tmp/a b/c.hpn"), "file:///tmp/a%20b/c.hpn");
  EXPECT_EQ(uri_to_path(path_to_uri("/tmp/x/../y.hpn")), "/tmp/y.hpn");
  EXPECT_EQ(uri_to_path("untitled:Untitled-1").rfind("/nonexistent/", 0), 0u);
}

TEST(Protocol, PositionsCountUtf16Units) {
  frontend::SourceFile f;
  f.text = "ab\n\xc3\xa9x\xf0\x9f\x98\x80y\n";  // é (2 bytes, 1 unit), 😀 (4 bytes, 2 units)
  f.index_lines();
  EXPECT_EQ(position_of(f, 4).line, 1u);
  EXPECT_EQ(position_of(f, 5).character, 1u);   // after é
  EXPECT_EQ(position_of(f, 10).character, 4u);  // after x and the emoji
  EXPECT_EQ(offset_of(f, Position{1, 4}), 10u);
  EXPECT_EQ(offset_of(f, Position{9, 0}), f.text.size());  // clamped
}

TEST(Index, ResolvesVariablesBeforeGlobalsAndPatternsWhereTheyAppear) {
  frontend::Compilation c("");
  ASSERT_TRUE(c.compile_text(R"(domain d
type T
fluent P(x: T): bool
fluent Q(x: T, y: T): bool
operator Op(X: T)
  achieves P(X)
{
  define S = { Y for Q(X, Y) = true in goal }
  pre 0: Q(X, X)
  prim none
}
)",
                             ""));
  Index ix(c);
  const std::string path = normal_path("domain.hpn");
  auto sym_at = [&](const std::string& needle, size_t skip = 0) {
    const std::string& text = c.sources().file(0).text;
    size_t at = text.find(needle);
    for (size_t i = 0; i < skip; ++i) at = text.find(needle, at + 1);
    const Occurrence* o = ix.occurrence_at(path, static_cast<uint32_t>(at));
    return o && o->symbol >= 0 ? &ix.symbols()[static_cast<size_t>(o->symbol)] : nullptr;
  };
  const Symbol* x = sym_at("X)", 0);
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->kind, SymKind::kVariable);
  EXPECT_EQ(x->detail, "parameter X: T");
  const Symbol* y = sym_at("Y for");
  ASSERT_NE(y, nullptr);
  EXPECT_EQ(y->kind, SymKind::kVariable);  // a comprehension's fresh variable
  const Symbol* q = sym_at("Q(X, X)");
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->kind, SymKind::kFluent);
  EXPECT_EQ(q->detail, "fluent Q(x: T, y: T): bool");
  EXPECT_EQ(ix.occurrences_of(ix.global("Q")).size(), 3u);  // declared, in the comprehension, in pre
  EXPECT_EQ(ix.find_key(ix.key(ix.global("P"))), ix.global("P"));
}

TEST(Server, AnswersASessionAndExitsCleanly) {
  std::ostringstream out;
  Server s("", out);
  auto msg = [](const std::string& method, const nlohmann::json& params, int id = -1) {
    nlohmann::json m = {{"jsonrpc", "2.0"}, {"method", method}, {"params", params}};
    if (id >= 0) m["id"] = id;
    return m.dump();
  };
  EXPECT_TRUE(s.handle(msg("textDocument/hover", nlohmann::json::object(), 1)));
  EXPECT_NE(out.str().find("-32002"), std::string::npos);
  EXPECT_TRUE(s.handle(msg("initialize", nlohmann::json::object(), 2)));
  EXPECT_NE(out.str().find("hoverProvider"), std::string::npos);
  EXPECT_TRUE(s.handle(msg(
      "textDocument/didOpen",
      {{"textDocument",
        {{"uri", "file:///nonexistent/d.hpn"}, {"version", 1}, {"text", "domain d\nfluent P(: bool\n"}}}})));
  EXPECT_NE(out.str().find("publishDiagnostics"), std::string::npos);
  EXPECT_NE(out.str().find("\"severity\":1"), std::string::npos);
  EXPECT_TRUE(s.handle("{not json"));
  EXPECT_NE(out.str().find("-32700"), std::string::npos);
  EXPECT_TRUE(s.handle(msg("shutdown", nullptr, 3)));
  EXPECT_FALSE(s.handle(msg("exit", nullptr)));
  EXPECT_EQ(s.exit_code(), 0);
}

}  // namespace
}  // namespace hpn::lsp
