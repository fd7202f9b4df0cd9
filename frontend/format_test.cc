// Unit tests of the formatter: canonical layout, comments kept, idempotence,
// and the token stream (hence the IR) left unchanged.
#include "frontend/format.h"

#include <gtest/gtest.h>

#include "frontend/lexer.h"

namespace hpn::frontend {
namespace {

std::string fmt(const std::string& text) {
  SourceManager sm;
  DiagEngine d;
  uint32_t f = sm.add("t.hpn", text);
  std::string out;
  EXPECT_TRUE(format_source(sm, f, d, &out));
  return out;
}

std::vector<std::string> tokens(const std::string& text) {
  SourceManager sm;
  DiagEngine d;
  uint32_t f = sm.add("t.hpn", text);
  std::vector<std::string> out;
  for (const auto& t : lex(sm, f, d, true)) out.push_back(text.substr(t.offset, t.length));
  return out;
}

TEST(Format, CanonicalLayout) {
  EXPECT_EQ(fmt("domain   d type A<B fluent F( o:A ):set<A>? operator X(O:A) achieves F(O)={O} { pre 1 "
                ":F(O)={} prim none }"),
            "domain d\ntype A < B\nfluent F(o: A): set<A>?\n\noperator X(O: A)\n  achieves F(O) = {O}\n{\n"
            "  pre 1: F(O) = {}\n  prim none\n}\n");
}

TEST(Format, KeepsCommentsAndIsIdempotent) {
  std::string src =
      "# head\ndomain d # trailing\n\n\n# before type\ntype A\noperator X achieves F() {\n  # inside\n  cost "
      "-1 * 2 # neg\n}\n";
  std::string once = fmt(src);
  EXPECT_EQ(fmt(once), once);
  EXPECT_NE(once.find("# inside"), std::string::npos);
  EXPECT_NE(once.find("domain d # trailing"), std::string::npos);
  EXPECT_NE(once.find("cost -1 * 2 # neg"), std::string::npos);
  EXPECT_EQ(tokens(once), tokens(src));
}

// Found by the fuzzer: `set< =` written tight read back as `set <=`.
TEST(Format, NeverGluesTwoTokensIntoOne) {
  for (std::string src : {"domain d\nfluent F(): set< = x\n", "domain d\nfluent F(): set< == x\n",
                          "domain d\nfluent F(): set<< = x\n", "domain d\nfluent F(): set<>= x\n"}) {
    std::string once = fmt(src);
    EXPECT_EQ(tokens(once), tokens(src)) << once;
    EXPECT_EQ(fmt(once), once);
  }
}

}  // namespace
}  // namespace hpn::frontend
