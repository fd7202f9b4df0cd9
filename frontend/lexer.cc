// The hand-written lexer: one pass over the bytes, no backtracking.
#include "frontend/lexer.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <unordered_map>

namespace hpn::frontend {
namespace {

const std::unordered_map<std::string, Tok>& keywords() {
  static const std::unordered_map<std::string, Tok> k = {
      {"domain", Tok::kDomain},     {"problem", Tok::kProblem},
      {"for", Tok::kFor},           {"import", Tok::kImport},
      {"type", Tok::kType},         {"fluent", Tok::kFluent},
      {"test", Tok::kTest},         {"operator", Tok::kOperator},
      {"achieves", Tok::kAchieves}, {"define", Tok::kDefine},
      {"exists", Tok::kExists},     {"in", Tok::kIn},
      {"pre", Tok::kPre},           {"effect", Tok::kEffect},
      {"forall", Tok::kForall},     {"prim", Tok::kPrim},
      {"none", Tok::kNone},         {"cost", Tok::kCost},
      {"conflict", Tok::kConflict}, {"when", Tok::kWhen},
      {"and", Tok::kAnd},           {"or", Tok::kOr},
      {"not", Tok::kNot},           {"true", Tok::kTrue},
      {"false", Tok::kFalse},       {"nothing", Tok::kNothing},
      {"goal", Tok::kGoal},         {"start", Tok::kStart},
      {"home", Tok::kHome},         {"init", Tok::kInit},
      {"world", Tok::kWorld},       {"objects", Tok::kObjects},
  };
  return k;
}

// Length of a valid UTF-8 sequence at p (1..4), or 0 if invalid.
size_t utf8_length(const unsigned char* p, const unsigned char* end) {
  unsigned char c = p[0];
  size_t n;
  uint32_t cp;
  if (c < 0x80) return 1;
  if ((c & 0xE0) == 0xC0) {
    n = 2;
    cp = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    n = 3;
    cp = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    n = 4;
    cp = c & 0x07;
  } else
    return 0;
  if (static_cast<size_t>(end - p) < n) return 0;
  for (size_t i = 1; i < n; ++i) {
    if ((p[i] & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (p[i] & 0x3F);
  }
  if ((n == 2 && cp < 0x80) || (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000) || cp > 0x10FFFF ||
      (cp >= 0xD800 && cp <= 0xDFFF)) {
    return 0;
  }
  return n;
}

std::string hex(unsigned char c) {
  const char* d = "0123456789abcdef";
  return std::string{d[c >> 4], d[c & 15]};
}

std::string clip(std::string s) {
  if (s.size() > 40) s = s.substr(0, 32) + "...(" + std::to_string(s.size()) + " digits)";
  return s;
}

bool is_ident_start(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

bool is_reserved(Tok t) { return t >= Tok::kDomain; }

const char* tok_spelling(Tok t) {
  switch (t) {
    case Tok::kEof: return "end of file";
    case Tok::kIdent: return "identifier";
    case Tok::kInt: return "integer";
    case Tok::kReal: return "number";
    case Tok::kString: return "string";
    case Tok::kComment: return "comment";
    case Tok::kLParen: return "'('";
    case Tok::kRParen: return "')'";
    case Tok::kLBrace: return "'{'";
    case Tok::kRBrace: return "'}'";
    case Tok::kComma: return "','";
    case Tok::kColon: return "':'";
    case Tok::kDot: return "'.'";
    case Tok::kQuestion: return "'?'";
    case Tok::kAssign: return "'='";
    case Tok::kEqEq: return "'=='";
    case Tok::kNe: return "'!='";
    case Tok::kLt: return "'<'";
    case Tok::kLe: return "'<='";
    case Tok::kGt: return "'>'";
    case Tok::kGe: return "'>='";
    case Tok::kPlus: return "'+'";
    case Tok::kMinus: return "'-'";
    case Tok::kStar: return "'*'";
    case Tok::kSlash: return "'/'";
    default: break;
  }
  for (const auto& [name, tok] : keywords()) {
    if (tok == t) {
      static thread_local std::string s;
      s = "'" + name + "'";
      return s.c_str();
    }
  }
  return "token";
}

Tokens lex(const SourceManager& sm, uint32_t file, DiagEngine& diags, bool keep_comments,
           ir::Deadline* deadline) {
  const std::string& src = sm.file(file).text;
  const auto* bytes = reinterpret_cast<const unsigned char*>(src.data());
  const auto* end = bytes + src.size();
  Tokens out;
  uint32_t newlines = 0;
  bool in_garbage = false;
  size_t i = 0;
  auto loc = [&](size_t off, size_t len) {
    return ir::SourceLoc::make(file, static_cast<uint32_t>(off), static_cast<uint32_t>(len));
  };
  auto push = [&](Tok k, size_t start, size_t len) -> Token& {
    Token t;
    t.kind = k;
    t.offset = static_cast<uint32_t>(start);
    t.length = static_cast<uint32_t>(len);
    t.newlines_before = newlines;
    newlines = 0;
    in_garbage = false;
    out.push_back(std::move(t));
    return out.back();
  };

  if (src.find('\0') != std::string::npos) {
    diags.report(DiagKind::NotText, loc(src.find('\0'), 1));
    Token eof;
    eof.offset = static_cast<uint32_t>(src.size());
    out.push_back(eof);
    return out;
  }

  while (i < src.size() && !diags.file_saturated(file)) {
    if (deadline && deadline->passed()) {
      diags.report_limit(*deadline, "reading " + sm.file(file).path);
      break;
    }
    char c = src[i];
    if (c == '\n') {
      ++newlines;
      ++i;
      in_garbage = false;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
      in_garbage = false;
      continue;
    }
    size_t start = i;
    if (c == '#') {
      while (i < src.size() && src[i] != '\n') {
        size_t n = utf8_length(bytes + i, end);
        if (n == 0) {
          diags.report(DiagKind::InvalidUtf8, loc(i, 1), {hex(bytes[i])});
          n = 1;
        }
        i += n;
      }
      if (keep_comments) push(Tok::kComment, start, i - start).text = src.substr(start, i - start);
      continue;
    }
    if (is_ident_start(c)) {
      while (i < src.size() && (is_ident_start(src[i]) || is_digit(src[i]))) ++i;
      std::string word = src.substr(start, i - start);
      auto kw = keywords().find(word);
      Token& t = push(kw == keywords().end() ? Tok::kIdent : kw->second, start, i - start);
      t.text = std::move(word);
      continue;
    }
    if (is_digit(c)) {
      while (i < src.size() && is_digit(src[i])) ++i;
      bool real = false;
      if (i + 1 < src.size() && src[i] == '.' && is_digit(src[i + 1])) {
        real = true;
        ++i;
        while (i < src.size() && is_digit(src[i])) ++i;
      }
      if (i < src.size() && (src[i] == 'e' || src[i] == 'E')) {
        size_t j = i + 1;
        if (j < src.size() && (src[j] == '+' || src[j] == '-')) ++j;
        if (j < src.size() && is_digit(src[j])) {
          real = true;
          i = j;
          while (i < src.size() && is_digit(src[i])) ++i;
        }
      }
      std::string text = src.substr(start, i - start);
      Token& t = push(real ? Tok::kReal : Tok::kInt, start, i - start);
      if (real) {
        errno = 0;
        double v = std::strtod(text.c_str(), nullptr);
        if (!std::isfinite(v)) diags.report(DiagKind::RealOutOfRange, loc(start, i - start), {clip(text)});
        t.rval = std::isfinite(v) ? v : 0;
        t.out_of_range = !std::isfinite(v);
      } else {
        uint64_t v = 0;
        bool overflow = false;
        for (char d : text) {
          uint64_t digit = static_cast<uint64_t>(d - '0');
          if (v > (static_cast<uint64_t>(INT64_MAX) - digit) / 10) {
            overflow = true;
            break;
          }
          v = v * 10 + digit;
        }
        if (overflow) diags.report(DiagKind::IntTooLarge, loc(start, i - start), {clip(text)});
        t.ival = overflow ? 0 : static_cast<int64_t>(v);
        t.out_of_range = overflow;
        t.rval = static_cast<double>(t.ival);
      }
      t.text = text.size() > 64 ? text.substr(0, 64) : text;
      continue;
    }
    if (c == '"') {
      ++i;
      std::string value;
      bool closed = false;
      while (i < src.size() && src[i] != '\n') {
        if (src[i] == '"') {
          closed = true;
          ++i;
          break;
        }
        if (src[i] == '\\') {
          if (i + 1 < src.size() && (src[i + 1] == '"' || src[i + 1] == '\\')) {
            value += src[i + 1];
            i += 2;
            continue;
          }
          std::string what = i + 1 < src.size() && src[i + 1] != '\n' ? std::string(1, src[i + 1]) : "";
          diags.report(DiagKind::BadEscape, loc(i, 2), {what});
          i += what.empty() ? 1 : 2;
          continue;
        }
        size_t n = utf8_length(bytes + i, end);
        if (n == 0) {
          diags.report(DiagKind::InvalidUtf8, loc(i, 1), {hex(bytes[i])});
          n = 1;
        }
        value.append(src, i, n);
        i += n;
      }
      if (!closed) diags.report(DiagKind::UnterminatedString, loc(start, 1));
      push(Tok::kString, start, i - start).text = std::move(value);
      continue;
    }
    Tok k = Tok::kEof;
    size_t len = 1;
    char n = i + 1 < src.size() ? src[i + 1] : '\0';
    switch (c) {
      case '(': k = Tok::kLParen; break;
      case ')': k = Tok::kRParen; break;
      case '{': k = Tok::kLBrace; break;
      case '}': k = Tok::kRBrace; break;
      case ',': k = Tok::kComma; break;
      case ':': k = Tok::kColon; break;
      case '.': k = Tok::kDot; break;
      case '?': k = Tok::kQuestion; break;
      case '+': k = Tok::kPlus; break;
      case '-': k = Tok::kMinus; break;
      case '*': k = Tok::kStar; break;
      case '/': k = Tok::kSlash; break;
      case '=':
        if (n == '=') {
          k = Tok::kEqEq;
          len = 2;
        } else
          k = Tok::kAssign;
        break;
      case '!':
        if (n == '=') {
          k = Tok::kNe;
          len = 2;
        }
        break;
      case '<':
        if (n == '=') {
          k = Tok::kLe;
          len = 2;
        } else
          k = Tok::kLt;
        break;
      case '>':
        if (n == '=') {
          k = Tok::kGe;
          len = 2;
        } else
          k = Tok::kGt;
        break;
      default: break;
    }
    if (k != Tok::kEof) {
      push(k, start, len);
      i += len;
      continue;
    }
    // Not a token: report once per run of garbage.
    size_t ulen = utf8_length(bytes + i, end);
    if (!in_garbage) {
      if (ulen == 0)
        diags.report(DiagKind::InvalidUtf8, loc(i, 1), {hex(bytes[i])});
      else
        diags.report(DiagKind::UnexpectedChar, loc(i, ulen), {src.substr(i, ulen)});
    }
    in_garbage = true;
    i += ulen == 0 ? 1 : ulen;
  }
  Token eof;
  eof.kind = Tok::kEof;
  eof.offset = static_cast<uint32_t>(src.size());
  eof.newlines_before = newlines;
  out.push_back(eof);
  return out;
}

}  // namespace hpn::frontend
