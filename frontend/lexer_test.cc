// Unit tests of the lexer: tokens, numbers and their limits, strings, bad bytes.
#include "frontend/lexer.h"

#include <gtest/gtest.h>

namespace hpn::frontend {
namespace {

struct Lexed {
  SourceManager sm;
  DiagEngine diags;
  Tokens toks;
  std::string messages() const {
    std::string s;
    for (const auto& d : diags.diagnostics()) s += d.message + "\n";
    return s;
  }
};

Lexed run(const std::string& text, bool comments = false) {
  Lexed l;
  uint32_t f = l.sm.add("t.hpn", text);
  l.toks = lex(l.sm, f, l.diags, comments);
  return l;
}

TEST(Lexer, KeywordsIdentifiersAndPunctuation) {
  auto l = run("operator Pick(O: Object) achieves Holding() = O { pre 0: x <= 1 != 2 == 3 }");
  std::vector<Tok> kinds;
  for (const auto& t : l.toks) kinds.push_back(t.kind);
  std::vector<Tok> want = {
      Tok::kOperator, Tok::kIdent, Tok::kLParen, Tok::kIdent,  Tok::kColon,  Tok::kIdent, Tok::kRParen,
      Tok::kAchieves, Tok::kIdent, Tok::kLParen, Tok::kRParen, Tok::kAssign, Tok::kIdent, Tok::kLBrace,
      Tok::kPre,      Tok::kInt,   Tok::kColon,  Tok::kIdent,  Tok::kLe,     Tok::kInt,   Tok::kNe,
      Tok::kInt,      Tok::kEqEq,  Tok::kInt,    Tok::kRBrace, Tok::kEof};
  EXPECT_EQ(kinds, want);
  EXPECT_FALSE(l.diags.has_errors());
}

TEST(Lexer, Numbers) {
  auto l = run("0 42 3.25 1e3 2.5E-2 7.");
  ASSERT_GE(l.toks.size(), 7u);
  EXPECT_EQ(l.toks[0].kind, Tok::kInt);
  EXPECT_EQ(l.toks[1].ival, 42);
  EXPECT_EQ(l.toks[2].kind, Tok::kReal);
  EXPECT_DOUBLE_EQ(l.toks[2].rval, 3.25);
  EXPECT_DOUBLE_EQ(l.toks[3].rval, 1000);
  EXPECT_DOUBLE_EQ(l.toks[4].rval, 0.025);
  EXPECT_EQ(l.toks[5].kind, Tok::kInt);  // "7." is 7 then '.'
  EXPECT_EQ(l.toks[6].kind, Tok::kDot);
}

TEST(Lexer, IntegerLimits) {
  EXPECT_FALSE(run("9223372036854775807").diags.has_errors());
  auto l = run("9223372036854775808");
  ASSERT_EQ(l.diags.error_count(), 1);
  EXPECT_EQ(l.messages(), "integer 9223372036854775808 does not fit in 64 bits\n");
  auto huge = run(std::string(300, '9'));
  EXPECT_EQ(huge.diags.error_count(), 1);
  EXPECT_NE(huge.messages().find("(300 digits)"), std::string::npos);
}

TEST(Lexer, RealOutOfRange) {
  auto l = run("1e999");
  EXPECT_EQ(l.messages(), "number 1e999 is not a finite double\n");
}

TEST(Lexer, Strings) {
  auto l = run(R"("a \"quoted\" \\ path")");
  ASSERT_EQ(l.toks[0].kind, Tok::kString);
  EXPECT_EQ(l.toks[0].text, "a \"quoted\" \\ path");
  EXPECT_EQ(run("\"abc\n").messages(), "string is not terminated before the end of the line\n");
  EXPECT_NE(run("\"a\\nb\"").messages().find("unknown escape '\\n'"), std::string::npos);
}

TEST(Lexer, BadBytes) {
  EXPECT_EQ(run(std::string("a\0b", 3)).messages(), "file is not text: it contains a NUL byte\n");
  EXPECT_EQ(run("type \xff").messages(), "invalid UTF-8 byte 0xff\n");
  EXPECT_EQ(run("# caf\xc3\xa9\n").diags.error_count(), 0);  // valid UTF-8 in a comment
  EXPECT_EQ(run("x \xc3\xa9").messages(), "unexpected character '\xc3\xa9'\n");
  // A run of garbage gives one error, not one per byte.
  EXPECT_EQ(run("$$$$$$$$ @@@").diags.error_count(), 2);
}

TEST(Lexer, CommentsAndLineBreaks) {
  auto l = run("a # one\n\nb", true);
  ASSERT_EQ(l.toks.size(), 4u);
  EXPECT_EQ(l.toks[1].kind, Tok::kComment);
  EXPECT_EQ(l.toks[1].text, "# one");
  EXPECT_EQ(l.toks[2].newlines_before, 2u);
  EXPECT_EQ(run("a # one\nb").toks.size(), 3u);  // dropped unless asked for
}

}  // namespace
}  // namespace hpn::frontend
