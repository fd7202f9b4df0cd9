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

bool format_source(const SourceManager& sm, uint32_t file, DiagEngine& diags, std::string* out) {
  int before = diags.error_count();
  Tokens toks = lex(sm, file, diags, /*keep_comments=*/true);
  if (diags.error_count() != before) return false;
  const std::string& src = sm.file(file).text;

  enum Brace { kBlock, kInline, kTight };
  std::vector<Brace> braces;
  int block_depth = 0, paren = 0, angle = 0;
  bool block_pending = false, world_pending = false, in_world = false;
  bool prev_unary = false, prev_comment = false;
  bool prev_trailing = false;  // the comment just written ends a line of code
  std::string o;
  const Token* prev = nullptr;

  auto newline = [&](int indent, bool blank) {
    while (!o.empty() && o.back() == ' ') o.pop_back();
    if (!o.empty()) o += blank ? "\n\n" : "\n";
    o += std::string(static_cast<size_t>(std::max(indent, 0)) * 2, ' ');
  };
  auto spelling = [&](const Token& t) { return src.substr(t.offset, t.length); };

  for (size_t at = 0; at < toks.size(); ++at) {
    const Token& t = toks[at];
    if (t.kind == Tok::kEof) break;
    bool inline_open = !braces.empty() && braces.back() != kBlock;
    bool at_stmt_level = paren == 0 && !inline_open;
    bool blank = t.newlines_before >= 2;
    bool closes_block = t.kind == Tok::kRBrace && !braces.empty() && braces.back() == kBlock;
    bool opens_block = t.kind == Tok::kLBrace && at_stmt_level && (block_pending || world_pending) &&
                       !(prev && expects_operand(prev->kind) && prev->kind != Tok::kWorld);

    if (!prev) {
      // first token: nothing before it
    } else if (t.kind == Tok::kComment) {
      if (t.newlines_before > 0 || prev_comment)
        newline(block_depth + (paren > 0 ? 2 : 0), blank);
      else
        o += " ";
    } else if (prev_comment) {
      // After a trailing comment the line break is the one the code before it
      // asks for: an operator or world block still gets its blank line.
      bool force_blank = prev_trailing && block_depth == 0 && at_stmt_level &&
                         (t.kind == Tok::kOperator || t.kind == Tok::kWorld);
      newline(closes_block ? block_depth - 1 : block_depth + (paren > 0 || inline_open ? 2 : 0),
              blank || force_blank);
    } else if (closes_block) {
      newline(block_depth - 1, false);
    } else if (block_depth == 0 && at_stmt_level && is_top_starter(t)) {
      newline(0, blank || t.kind == Tok::kOperator || t.kind == Tok::kWorld);
    } else if (t.kind == Tok::kAchieves && at_stmt_level) {
      newline(block_depth + 1, false);
    } else if (opens_block && block_pending) {
      newline(block_depth, false);
    } else if (block_depth > 0 && at_stmt_level && !in_world && is_clause_start(t.kind)) {
      newline(block_depth, blank);
    } else if (in_world && at_stmt_level && is_world_starter(t) &&
               (prev->kind == Tok::kRParen || prev->kind == Tok::kLBrace || prev->kind == Tok::kRBrace ||
                prev->kind == Tok::kInt || prev->kind == Tok::kReal)) {
      newline(block_depth, blank);
    } else if (prev->kind == Tok::kLBrace && braces.size() && braces.back() == kBlock) {
      newline(block_depth, false);
    } else if (t.newlines_before > 0) {
      newline(block_depth + 2, false);
    } else {
      // Same line: decide the space.
      bool space = true;
      Tok p = prev->kind;
      if (p == Tok::kLParen || t.kind == Tok::kRParen || t.kind == Tok::kComma || t.kind == Tok::kColon ||
          t.kind == Tok::kQuestion || t.kind == Tok::kDot || prev_unary) {
        space = false;
      } else if (t.kind == Tok::kLParen) {
        space = !((p == Tok::kIdent && prev->text != "at") || p == Tok::kObjects || p == Tok::kLParen ||
                  (p == Tok::kLBrace && !braces.empty() && braces.back() == kTight));
      } else if (t.kind == Tok::kLt && p == Tok::kIdent && (prev->text == "set" || prev->text == "seq")) {
        space = false;
      } else if (p == Tok::kLt && angle > 0) {
        space = false;
      } else if (t.kind == Tok::kGt && angle > 0) {
        space = false;
      } else if (p == Tok::kLBrace && t.kind == Tok::kRBrace) {
        space = false;
      } else if (p == Tok::kLBrace && !braces.empty() && braces.back() == kTight) {
        space = false;
      } else if (t.kind == Tok::kRBrace && !braces.empty() && braces.back() == kTight) {
        space = false;
      }
      if (!space && t.kind != Tok::kComment && would_glue(o, spelling(t))) space = true;
      if (space) o += " ";
    }

    o += t.kind == Tok::kComment ? t.text : spelling(t);
    while (t.kind == Tok::kComment && !o.empty() &&
           (o.back() == ' ' || o.back() == '\t' || o.back() == '\r')) {
      o.pop_back();
    }

    // Update the structure.
    prev_unary = t.kind == Tok::kMinus && (!prev || expects_operand(prev->kind));
    prev_trailing = t.kind == Tok::kComment && prev && prev->kind != Tok::kComment && t.newlines_before == 0;
    prev_comment = t.kind == Tok::kComment;
    switch (t.kind) {
      case Tok::kOperator:
        if (block_depth == 0) block_pending = true;
        break;
      case Tok::kWorld:
        if (block_depth == 0) world_pending = true;
        break;
      case Tok::kLParen: ++paren; break;
      case Tok::kRParen:
        if (paren > 0) --paren;
        break;
      case Tok::kLt:
        if (prev && prev->kind == Tok::kIdent && (prev->text == "set" || prev->text == "seq")) ++angle;
        break;
      case Tok::kGt:
        if (angle > 0) --angle;
        break;
      case Tok::kLBrace:
        if (opens_block) {
          braces.push_back(kBlock);
          ++block_depth;
          if (world_pending) in_world = true;
          block_pending = world_pending = false;
        } else {
          // A world's discrete prior is written tight, as BELIEF.md writes it.
          braces.push_back(!in_world && spaced_braces(toks, at) ? kInline : kTight);
        }
        break;
      case Tok::kRBrace:
        if (!braces.empty()) {
          if (braces.back() == kBlock) {
            --block_depth;
            if (block_depth == 0) in_world = false;
          }
          braces.pop_back();
        }
        break;
      default: break;
    }
    if (t.kind != Tok::kComment)
      prev = &t;
    else if (!prev)
      prev = &t;
  }
  while (!o.empty() && (o.back() == ' ' || o.back() == '\n')) o.pop_back();
  if (!o.empty()) o += "\n";
  *out = std::move(o);
  return true;
}

}  // namespace hpn::frontend
