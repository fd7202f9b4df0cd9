// The token-stream formatter.
#include "frontend/format.h"

#include <cctype>
#include <cstring>
#include <vector>

#include "frontend/lexer.h"

namespace hpn::frontend {
namespace {

bool is_top_starter(const Token& t) {
  switch (t.kind) {
    case Tok::kDomain:
    case Tok::kProblem:
    case Tok::kImport:
    case Tok::kType:
    case Tok::kFluent:
    case Tok::kConflict:
    case Tok::kOperator:
    case Tok::kInit:
    case Tok::kGoal:
    case Tok::kWorld: return true;
    default:
      return t.kind == Tok::kIdent && (t.text == "object" || t.text == "builtin") && t.newlines_before > 0;
  }
}

bool is_clause_start(Tok k) {
  return k == Tok::kDefine || k == Tok::kExists || k == Tok::kPre || k == Tok::kEffect || k == Tok::kPrim ||
         k == Tok::kCost;
}

bool is_world_starter(const Token& t) {
  if (t.kind == Tok::kHome) return true;
  if (t.kind != Tok::kIdent) return false;
  return t.text == "workspace" || t.text == "robot" || t.text == "region" || t.text == "obstacle" ||
         t.text == "body" || t.text == "sensor" || t.text == "grasp" || t.text == "confidence";
}

// Tokens after which a '-' is unary.
bool expects_operand(Tok k) {
  switch (k) {
    case Tok::kLParen:
    case Tok::kLBrace:
    case Tok::kComma:
    case Tok::kColon:
    case Tok::kAssign:
    case Tok::kEqEq:
    case Tok::kNe:
    case Tok::kLt:
    case Tok::kLe:
    case Tok::kGt:
    case Tok::kGe:
    case Tok::kPlus:
    case Tok::kMinus:
    case Tok::kStar:
    case Tok::kSlash:
    case Tok::kDot: return true;
    case Tok::kTrue:
    case Tok::kFalse:
    case Tok::kNothing:
    case Tok::kStart:
    case Tok::kGoal:
    case Tok::kHome: return false;  // values
    default: return is_reserved(k);
  }
}

// A braced list is written `{ a, b }` (spaced) when it has several elements or
// is a comprehension, and `{a}` otherwise.
bool spaced_braces(const Tokens& toks, size_t open) {
  int depth = 0;
  for (size_t i = open + 1; i < toks.size(); ++i) {
    Tok k = toks[i].kind;
    if (k == Tok::kLBrace || k == Tok::kLParen)
      ++depth;
    else if (k == Tok::kRParen)
      --depth;
    else if (k == Tok::kRBrace) {
      if (depth == 0) return false;
      --depth;
    } else if (depth == 0 && (k == Tok::kComma || k == Tok::kFor)) {
      return true;
    } else if (k == Tok::kEof) {
      return false;
    }
  }
  return false;
}

// Whether writing `next` right after `out` would lex as other tokens than
// the two written apart: `<` then `=` reads as `<=`, `a` then `b` as `ab`.
bool would_glue(const std::string& out, const std::string& next) {
  if (out.empty() || next.empty()) return false;
  char c = out.back(), d = next.front();
  auto word = [](char x) { return std::isalnum(static_cast<unsigned char>(x)) || x == '_'; };
  auto digit = [](char x) { return std::isdigit(static_cast<unsigned char>(x)) != 0; };
  return (std::strchr("=!<>", c) && d == '=') || (word(c) && word(d)) || (digit(c) && d == '.') ||
         (c == '.' && digit(d));
}

}  // namespace

namespace {

// The layout, token by token: what goes before each (a line break with its
// indent, a space or nothing), then the token, then the brackets and blocks
// it opens or closes.
class Formatter {
 public:
  Formatter(const Tokens& toks, const std::string& src) : toks_(toks), src_(src) {}

  std::string run() {
    for (size_t at = 0; at < toks_.size(); ++at) {
      const Token& t = toks_[at];
      if (t.kind == Tok::kEof) break;
      bool inline_open = !braces_.empty() && braces_.back() != kBlock;
      bool at_stmt_level = paren_ == 0 && !inline_open;
      bool opens_block = t.kind == Tok::kLBrace && at_stmt_level && (block_pending_ || world_pending_) &&
                         !(prev_ && expects_operand(prev_->kind) && prev_->kind != Tok::kWorld);
      if (prev_) before(t, inline_open, at_stmt_level, opens_block);
      o_ += t.kind == Tok::kComment ? t.text : spelling(t);
      while (t.kind == Tok::kComment && !o_.empty() &&
             (o_.back() == ' ' || o_.back() == '\t' || o_.back() == '\r')) {
        o_.pop_back();
      }
      after(t, at, opens_block);
    }
    while (!o_.empty() && (o_.back() == ' ' || o_.back() == '\n')) o_.pop_back();
    if (!o_.empty()) o_ += "\n";
    return std::move(o_);
  }

 private:
  enum Brace { kBlock, kInline, kTight };

  void newline(int indent, bool blank) {
    while (!o_.empty() && o_.back() == ' ') o_.pop_back();
    if (!o_.empty()) o_ += blank ? "\n\n" : "\n";
    o_ += std::string(static_cast<size_t>(std::max(indent, 0)) * 2, ' ');
  }
  std::string spelling(const Token& t) const { return src_.substr(t.offset, t.length); }

  // What goes between the token before and t.
  void before(const Token& t, bool inline_open, bool at_stmt_level, bool opens_block) {
    bool blank = t.newlines_before >= 2;
    bool closes_block = t.kind == Tok::kRBrace && !braces_.empty() && braces_.back() == kBlock;
    if (t.kind == Tok::kComment) {
      if (t.newlines_before > 0 || prev_comment_)
        newline(block_depth_ + (paren_ > 0 ? 2 : 0), blank);
      else
        o_ += " ";
    } else if (prev_comment_) {
      // After a trailing comment the line break is the one the code before it
      // asks for: an operator or world block still gets its blank line.
      bool force_blank = prev_trailing_ && block_depth_ == 0 && at_stmt_level &&
                         (t.kind == Tok::kOperator || t.kind == Tok::kWorld);
      newline(closes_block ? block_depth_ - 1 : block_depth_ + (paren_ > 0 || inline_open ? 2 : 0),
              blank || force_blank);
    } else if (closes_block) {
      newline(block_depth_ - 1, false);
    } else if (block_depth_ == 0 && at_stmt_level && is_top_starter(t)) {
      newline(0, blank || t.kind == Tok::kOperator || t.kind == Tok::kWorld);
    } else if (t.kind == Tok::kAchieves && at_stmt_level) {
      newline(block_depth_ + 1, false);
    } else if (opens_block && block_pending_) {
      newline(block_depth_, false);
    } else if (block_depth_ > 0 && at_stmt_level && !in_world_ && is_clause_start(t.kind)) {
      newline(block_depth_, blank);
    } else if (in_world_ && at_stmt_level && is_world_starter(t) &&
               (prev_->kind == Tok::kRParen || prev_->kind == Tok::kLBrace || prev_->kind == Tok::kRBrace ||
                prev_->kind == Tok::kInt || prev_->kind == Tok::kReal)) {
      newline(block_depth_, blank);
    } else if (prev_->kind == Tok::kLBrace && braces_.size() && braces_.back() == kBlock) {
      newline(block_depth_, false);
    } else if (t.newlines_before > 0) {
      newline(block_depth_ + 2, false);
    } else if (same_line_space(t) || (t.kind != Tok::kComment && would_glue(o_, spelling(t)))) {
      o_ += " ";
    }
  }

  // On one line: is there a space between the token before and t?
  bool same_line_space(const Token& t) const {
    Tok p = prev_->kind;
    if (p == Tok::kLParen || t.kind == Tok::kRParen || t.kind == Tok::kComma || t.kind == Tok::kColon ||
        t.kind == Tok::kQuestion || t.kind == Tok::kDot || prev_unary_)
      return false;
    if (t.kind == Tok::kLParen)
      return !((p == Tok::kIdent && prev_->text != "at") || p == Tok::kObjects || p == Tok::kLParen ||
               (p == Tok::kLBrace && !braces_.empty() && braces_.back() == kTight));
    if (t.kind == Tok::kLt && p == Tok::kIdent && (prev_->text == "set" || prev_->text == "seq"))
      return false;
    if ((p == Tok::kLt || t.kind == Tok::kGt) && angle_ > 0) return false;
    if (p == Tok::kLBrace && t.kind == Tok::kRBrace) return false;
    bool tight = !braces_.empty() && braces_.back() == kTight;
    return !((p == Tok::kLBrace || t.kind == Tok::kRBrace) && tight);
  }

  // The structure after t: brackets, blocks, what the next token follows.
  void after(const Token& t, size_t at, bool opens_block) {
    prev_unary_ = t.kind == Tok::kMinus && (!prev_ || expects_operand(prev_->kind));
    prev_trailing_ =
        t.kind == Tok::kComment && prev_ && prev_->kind != Tok::kComment && t.newlines_before == 0;
    prev_comment_ = t.kind == Tok::kComment;
    switch (t.kind) {
      case Tok::kOperator:
        if (block_depth_ == 0) block_pending_ = true;
        break;
      case Tok::kWorld:
        if (block_depth_ == 0) world_pending_ = true;
        break;
      case Tok::kLParen: ++paren_; break;
      case Tok::kRParen:
        if (paren_ > 0) --paren_;
        break;
      case Tok::kLt:
        if (prev_ && prev_->kind == Tok::kIdent && (prev_->text == "set" || prev_->text == "seq")) ++angle_;
        break;
      case Tok::kGt:
        if (angle_ > 0) --angle_;
        break;
      case Tok::kLBrace:
        if (opens_block) {
          braces_.push_back(kBlock);
          ++block_depth_;
          if (world_pending_) in_world_ = true;
          block_pending_ = world_pending_ = false;
        } else {
          // A world's discrete prior is written tight, as BELIEF.md writes it.
          braces_.push_back(!in_world_ && spaced_braces(toks_, at) ? kInline : kTight);
        }
        break;
      case Tok::kRBrace:
        if (!braces_.empty()) {
          if (braces_.back() == kBlock) {
            --block_depth_;
            if (block_depth_ == 0) in_world_ = false;
          }
          braces_.pop_back();
        }
        break;
      default: break;
    }
    if (t.kind != Tok::kComment || !prev_) prev_ = &t;
  }

  const Tokens& toks_;
  const std::string& src_;
  std::vector<Brace> braces_;
  int block_depth_ = 0, paren_ = 0, angle_ = 0;
  bool block_pending_ = false, world_pending_ = false, in_world_ = false;
  bool prev_unary_ = false, prev_comment_ = false;
  bool prev_trailing_ = false;  // the comment just written ends a line of code
  std::string o_;
  const Token* prev_ = nullptr;
};

}  // namespace

bool format_source(const SourceManager& sm, uint32_t file, DiagEngine& diags, std::string* out) {
  int before = diags.error_count();
  Tokens toks = lex(sm, file, diags, /*keep_comments=*/true);
  if (diags.error_count() != before) return false;
  *out = Formatter(toks, sm.file(file).text).run();
  return true;
}

}  // namespace hpn::frontend
