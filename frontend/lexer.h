// The lexer of the .hpn language: UTF-8 text in, a vector of tokens out.
// It never fails: bad bytes, bad numbers and unterminated strings become
// diagnostics and the lexer carries on. Each token records how many line
// breaks precede it and, when asked, comments are kept as tokens for `fmt`.
#pragma once
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "frontend/diagnostics.h"
#include "ir/deadline.h"

namespace hpn::frontend {

enum class Tok : uint8_t {
  kEof,
  kIdent,
  kInt,
  kReal,
  kString,
  kComment,
  // punctuation
  kLParen,
  kRParen,
  kLBrace,
  kRBrace,
  kComma,
  kColon,
  kDot,
  kQuestion,
  kAssign,
  kEqEq,
  kNe,
  kLt,
  kLe,
  kGt,
  kGe,
  kPlus,
  kMinus,
  kStar,
  kSlash,
  // reserved words
  kDomain,
  kProblem,
  kFor,
  kImport,
  kType,
  kFluent,
  kTest,
  kOperator,
  kAchieves,
  kDefine,
  kExists,
  kIn,
  kPre,
  kEffect,
  kForall,
  kPrim,
  kNone,
  kCost,
  kConflict,
  kWhen,
  kAnd,
  kOr,
  kNot,
  kTrue,
  kFalse,
  kNothing,
  kGoal,
  kStart,
  kHome,
  kInit,
  kWorld,
  kObjects,
};

const char* tok_spelling(Tok t);  // "'('", "identifier", "'operator'", ...
bool is_reserved(Tok t);

struct Token {
  Tok kind = Tok::kEof;
  uint32_t offset = 0;
  uint32_t length = 0;
  uint32_t newlines_before = 0;
  int64_t ival = 0;
  double rval = 0;
  bool out_of_range = false;  // a number too large, reported here, its value 0
  std::string text;           // identifier name, string value, comment text, or number spelling
};

// Lexes `file` (an index into `sm`). Comments are kept only if `keep_comments`.
// Past `deadline` (hpn solve's --timeout) it stops with E0811.
// In a deque: a large file's millions of tokens are never copied to grow
// one array (a pause of a quarter second that --timeout could not cut).
using Tokens = std::deque<Token>;
Tokens lex(const SourceManager& sm, uint32_t file, DiagEngine& diags, bool keep_comments = false,
           ir::Deadline* deadline = nullptr);

}  // namespace hpn::frontend
