// Parsing of domain and problem files into the AST.
#include "frontend/parser.h"

namespace hpn::frontend {
namespace {

struct SyntaxError {};  // thrown after a diagnostic; caught at the next sync point
struct Abort {};        // nesting limit: stop parsing the file

class Parser {
 public:
  Parser(const SourceManager& sm, uint32_t file, DiagEngine& diags, ir::Deadline deadline)
      : file_(file),
        path_(sm.file(file).path),
        diags_(diags),
        deadline_(deadline),
        toks_(lex(sm, file, diags, false, &deadline_)) {}

  ast::File run() {
    ast::File f;
    f.file = file_;
    if (diags_.limit_reached()) return f;  // lexing stopped
    try {
      if (at(Tok::kEof)) {
        if (!diags_.has_errors())
          diags_.report(DiagKind::EmptyFile, loc_of(cur()), {"'domain NAME' or 'problem NAME for DOMAIN'"});
        return f;
      }
      if (at(Tok::kDomain)) {
        f.kind = ast::File::kDomain;
        parse_domain(f.domain);
      } else if (at(Tok::kProblem)) {
        f.kind = ast::File::kProblem;
        parse_problem(f.problem);
      } else {
        error_expected("'domain' or 'problem'");
      }
    } catch (const SyntaxError&) {
    } catch (const Abort&) {
    }
    return f;
  }

 private:
  // ---- token helpers ----
  const Token& cur() const { return toks_[pos_]; }
  const Token& peek(size_t n = 1) const { return toks_[std::min(pos_ + n, toks_.size() - 1)]; }
  bool at(Tok k) const { return cur().kind == k; }
  bool at_ident(const char* word) const { return at(Tok::kIdent) && cur().text == word; }
  const Token& advance() {
    const Token& t = toks_[pos_];
    if (pos_ + 1 < toks_.size()) ++pos_;
    return t;
  }
  bool accept(Tok k) {
    if (!at(k)) return false;
    advance();
    return true;
  }
  ir::SourceLoc loc_of(const Token& t) const {
    return ir::SourceLoc::make(file_, t.offset, std::max<uint32_t>(1, t.length));
  }
  ir::SourceLoc span(ir::SourceLoc from) const {
    const Token& last = toks_[pos_ > 0 ? pos_ - 1 : 0];
    uint32_t end = last.offset + last.length;
    return ir::SourceLoc::make(file_, from.offset, end > from.offset ? end - from.offset : 1);
  }
  std::string describe(const Token& t) const {
    switch (t.kind) {
      case Tok::kIdent: return "identifier '" + clip(t.text) + "'";
      case Tok::kInt:
      case Tok::kReal: return "number " + clip(t.text);
      case Tok::kString: return "string";
      default: return tok_spelling(t.kind);
    }
  }
  static std::string clip(const std::string& s) { return s.size() > 40 ? s.substr(0, 40) + "..." : s; }

  [[noreturn]] void error_expected(const std::string& what) {
    if (at(Tok::kEof) && !open_.empty()) {
      const auto& [tok, l] = open_.back();
      diags_.report(DiagKind::Unclosed, l, {tok == Tok::kLBrace ? "{" : "("});
    } else {
      diags_.report(DiagKind::Expected, loc_of(cur()), {what, describe(cur())});
    }
    throw SyntaxError{};
  }
  const Token& expect(Tok k) {
    if (!at(k)) error_expected(tok_spelling(k));
    return advance();
  }
  // A name: identifier; reserved words are reported as such.
  std::pair<std::string, ir::SourceLoc> expect_name(const char* what = "a name") {
    if (is_reserved(cur().kind)) {
      diags_.report(DiagKind::ReservedName, loc_of(cur()), {cur().text});
      throw SyntaxError{};
    }
    if (!at(Tok::kIdent)) error_expected(what);
    const Token& t = advance();
    return {t.text, loc_of(t)};
  }
  void open(Tok k, const Token& t) { open_.emplace_back(k, loc_of(t)); }
  void close(Tok k) {
    expect(k);
    if (!open_.empty()) open_.pop_back();
  }

  struct DepthGuard {
    Parser& p;
    explicit DepthGuard(Parser& parser) : p(parser) {
      if (++p.depth_ > kMaxNesting) {
        p.diags_.report(DiagKind::NestingTooDeep, p.loc_of(p.cur()));
        throw Abort{};
      }
    }
    ~DepthGuard() { --p.depth_; }
  };

  bool saturated() const { return diags_.file_saturated(file_); }

  // ---- recovery ----
  bool at_top_starter() const {
    switch (cur().kind) {
      case Tok::kType:
      case Tok::kFluent:
      case Tok::kConflict:
      case Tok::kOperator:
      case Tok::kImport:
      case Tok::kInit:
      case Tok::kGoal:
      case Tok::kWorld:
      case Tok::kEof: return true;
      default: return (at_ident("object") || at_ident("builtin")) && cur().newlines_before > 0;
    }
  }
  void sync_top() {
    open_.clear();
    int depth = 0;
    while (!at(Tok::kEof)) {
      if (depth <= 0 && at_top_starter()) return;
      if (at(Tok::kLBrace)) ++depth;
      if (at(Tok::kRBrace)) --depth;
      advance();
    }
  }
  static bool is_clause_start(Tok k) {
    return k == Tok::kDefine || k == Tok::kExists || k == Tok::kPre || k == Tok::kEffect || k == Tok::kPrim ||
           k == Tok::kCost;
  }
  // Inside an operator body: skip to the next clause or the body's closing brace.
  void sync_clause() {
    int depth = 0;
    while (!at(Tok::kEof)) {
      if (depth == 0 && (is_clause_start(cur().kind) || at(Tok::kRBrace))) return;
      if (depth == 0 && (at(Tok::kOperator) || at(Tok::kFluent) || at(Tok::kType) || at(Tok::kConflict)))
        return;
      if (at(Tok::kLBrace) || at(Tok::kLParen)) ++depth;
      if ((at(Tok::kRBrace) || at(Tok::kRParen)) && depth > 0) --depth;
      advance();
    }
  }

  // ---- domains ----
  void parse_domain(ast::Domain& d) {
    d.loc = loc_of(advance());
    auto [name, l] = expect_name("the domain's name");
    d.name = name;
    d.name_loc = l;
    bool seen_decl = false;
    while (!at(Tok::kEof) && !saturated()) {
      try {
        switch (cur().kind) {
          case Tok::kImport: {
            ir::SourceLoc il = loc_of(advance());
            const Token& s = expect(Tok::kString);
            if (seen_decl) {
              diags_.report(DiagKind::ImportPlacement, il,
                            {"'import' must come before the domain's other declarations"});
            } else {
              d.imports.push_back({span(il), s.text, loc_of(s)});
            }
            break;
          }
          case Tok::kType:
            seen_decl = true;
            parse_type_decl(d);
            break;
          case Tok::kFluent:
            seen_decl = true;
            parse_fluent(d);
            break;
          case Tok::kConflict:
            seen_decl = true;
            parse_conflict(d);
            break;
          case Tok::kOperator:
            seen_decl = true;
            parse_operator(d);
            break;
          case Tok::kIdent:
            if (!at_ident("builtin")) {
              error_expected("a declaration (import, type, fluent, builtin, conflict or operator)");
              break;
            }
            seen_decl = true;
            parse_builtin_decl(d);
            break;
          case Tok::kInit:
          case Tok::kGoal:
          case Tok::kWorld:
            diags_.report(DiagKind::Expected, loc_of(cur()),
                          {"a domain declaration (type, fluent, builtin, conflict, operator)",
                           describe(cur()) + ", which belongs in a problem file"});
            advance();
            sync_top();
            break;
          default: error_expected("a declaration (import, type, fluent, builtin, conflict or operator)");
        }
      } catch (const SyntaxError&) {
        if (!at_top_starter()) advance();
        sync_top();
      }
    }
  }

  void parse_type_decl(ast::Domain& d) {
    ast::TypeDecl t;
    ir::SourceLoc start = loc_of(advance());
    auto [name, l] = expect_name("a type name");
    t.name = name;
    t.loc = l;
    if (accept(Tok::kLt)) {
      auto [p, pl] = expect_name("the parent type");
      t.parent = p;
      t.parent_loc = pl;
    }
    (void)start;
    d.types.push_back(std::move(t));
  }

  ast::TypeExpr parse_type() {
    DepthGuard g(*this);
    ast::TypeExpr t;
    ir::SourceLoc start = loc_of(cur());
    if ((at_ident("set") || at_ident("seq")) && peek().kind == Tok::kLt) {
      t.kind = cur().text == "set" ? ast::TypeExpr::kSet : ast::TypeExpr::kSeq;
      advance();
      advance();
      t.elem = std::make_unique<ast::TypeExpr>(parse_type());
      expect(Tok::kGt);
    } else {
      auto [name, l] = expect_name("a type");
      t.name = name;
    }
    t.loc = span(start);
    while (at(Tok::kQuestion)) {
      advance();
      ast::TypeExpr o;
      o.kind = ast::TypeExpr::kOptional;
      o.elem = std::make_unique<ast::TypeExpr>(std::move(t));
      o.loc = span(start);
      t = std::move(o);
    }
    return t;
  }

  std::vector<ast::ParamDecl> parse_params() {
    std::vector<ast::ParamDecl> ps;
    open(Tok::kLParen, expect(Tok::kLParen));
    if (!at(Tok::kRParen)) {
      do {
        ast::ParamDecl p;
        auto [name, l] = expect_name("a parameter name");
        p.name = name;
        p.loc = l;
        expect(Tok::kColon);
        p.type = parse_type();
        ps.push_back(std::move(p));
      } while (accept(Tok::kComma));
    }
    close(Tok::kRParen);
    return ps;
  }

  void parse_fluent(ast::Domain& d) {
    ast::FluentDecl f;
    advance();
    auto [name, l] = expect_name("a fluent name");
    f.name = name;
    f.loc = l;
    f.params = parse_params();
    expect(Tok::kColon);
    f.value = parse_type();
    if (accept(Tok::kAssign)) {
      expect(Tok::kTest);
      auto [tn, tl] = expect_name("the name of a test");
      f.test = tn;
      f.test_loc = tl;
    }
    d.fluents.push_back(std::move(f));
  }

  // builtin KIND NAME(params)[: RESULT]; KIND is `test` (a keyword) or a word.
  void parse_builtin_decl(ast::Domain& d) {
    ast::BuiltinDecl b;
    ir::SourceLoc start = loc_of(advance());
    b.kind_loc = loc_of(cur());
    if (accept(Tok::kTest)) {
      b.kind = "test";
    } else {
      auto [k, kl] = expect_name("the built-in's kind (test, function, suggester or primitive)");
      b.kind = k;
    }
    auto [name, l] = expect_name("the built-in's name");
    b.name = name;
    b.loc = l;
    b.params = parse_params();
    if (accept(Tok::kColon)) {
      b.has_result = true;
      b.result = parse_type();
    }
    b.decl_loc = span(start);
    d.builtins.push_back(std::move(b));
  }

  void parse_conflict(ast::Domain& d) {
    ast::ConflictDecl c;
    c.loc = loc_of(advance());
    do {
      c.lits.push_back(parse_literal());
    } while (accept(Tok::kComma));
    if (accept(Tok::kWhen)) c.when = parse_expr();
    c.loc = span(c.loc);
    d.conflicts.push_back(std::move(c));
  }

  void parse_operator(ast::Domain& d) {
    ast::OperatorDecl o;
    o.loc = loc_of(advance());
    auto [name, l] = expect_name("an operator name");
    o.name = name;
    o.name_loc = l;
    if (at(Tok::kLParen)) o.params = parse_params();
    expect(Tok::kAchieves);
    o.target = parse_literal();
    const Token& lb = expect(Tok::kLBrace);
    ir::SourceLoc body = loc_of(lb);
    while (!at(Tok::kRBrace)) {
      if (at(Tok::kEof) || saturated()) {
        if (!saturated()) diags_.report(DiagKind::Unclosed, body, {"{"});
        d.operators.push_back(std::move(o));
        throw SyntaxError{};
      }
      if (at(Tok::kOperator) || at(Tok::kFluent) || at(Tok::kType) || at(Tok::kConflict)) {
        diags_.report(DiagKind::Unclosed, body, {"{"});
        d.operators.push_back(std::move(o));
        return;
      }
      try {
        open_.clear();
        o.clauses.push_back(parse_clause());
      } catch (const SyntaxError&) {
        if (!is_clause_start(cur().kind) && !at(Tok::kRBrace)) advance();
        sync_clause();
      }
    }
    advance();
    d.operators.push_back(std::move(o));
  }

  ast::Clause parse_clause() {
    ast::Clause c;
    c.loc = loc_of(cur());
    switch (cur().kind) {
      case Tok::kDefine: {
        advance();
        c.kind = ast::ClauseKind::kDefine;
        auto [v, vl] = expect_name("a variable name");
        c.var = v;
        c.var_loc = vl;
        expect(Tok::kAssign);
        c.expr = parse_expr();
        break;
      }
      case Tok::kExists: {
        advance();
        c.kind = ast::ClauseKind::kExists;
        auto [v, vl] = expect_name("a variable name");
        c.var = v;
        c.var_loc = vl;
        expect(Tok::kIn);
        c.expr = parse_expr();
        if (c.expr->kind == ast::ExprKind::kSetLit) c.expr->kind = ast::ExprKind::kCandidates;
        break;
      }
      case Tok::kPre: {
        advance();
        c.kind = ast::ClauseKind::kPre;
        if (at(Tok::kInt)) {
          c.level_loc = loc_of(cur());
          c.level = advance().ival;
        } else if (!at(Tok::kColon)) {
          c.level_loc = loc_of(cur());
          std::string what = describe(cur());
          if (at(Tok::kMinus) || at(Tok::kReal)) {
            diags_.report(DiagKind::BadLevel, loc_of(cur()), {what});
            throw SyntaxError{};
          }
          error_expected("a level or ':'");
        }
        expect(Tok::kColon);
        if (accept(Tok::kForall)) {
          c.forall = true;
          auto [v, vl] = expect_name("a variable name");
          c.var = v;
          c.var_loc = vl;
          expect(Tok::kIn);
          c.expr = parse_additive();
          expect(Tok::kDot);
        }
        c.lit = parse_literal();
        break;
      }
      case Tok::kEffect: {
        advance();
        c.kind = ast::ClauseKind::kEffect;
        if (accept(Tok::kForall)) {
          c.forall = true;
          auto [v, vl] = expect_name("a variable name");
          c.var = v;
          c.var_loc = vl;
          expect(Tok::kColon);
          c.forall_type = parse_type();
          expect(Tok::kDot);
        }
        c.lit = parse_literal();
        break;
      }
      case Tok::kPrim: {
        advance();
        c.kind = ast::ClauseKind::kPrim;
        if (accept(Tok::kNone)) break;
        auto [p, pl] = expect_name("a primitive name or 'none'");
        c.prim = p;
        c.prim_loc = pl;
        if (at(Tok::kLParen)) c.args = parse_args();
        break;
      }
      case Tok::kCost:
        advance();
        c.kind = ast::ClauseKind::kCost;
        c.expr = parse_additive();
        break;
      default: error_expected("a clause (define, exists, pre, effect, prim or cost) or '}'");
    }
    c.loc = span(c.loc);
    return c;
  }

  // ---- literals and expressions ----
  ast::Literal parse_literal() {
    ast::Literal l;
    ir::SourceLoc start = loc_of(cur());
    if (accept(Tok::kNot)) l.negated = true;
    auto [name, nl] = expect_name("a fluent");
    l.fluent = name;
    l.fluent_loc = nl;
    l.args = parse_args();
    if (!l.negated && accept(Tok::kAssign)) l.value = parse_additive();
    l.loc = span(start);
    return l;
  }

  std::vector<ast::ExprPtr> parse_args() {
    DepthGuard g(*this);
    std::vector<ast::ExprPtr> args;
    open(Tok::kLParen, expect(Tok::kLParen));
    if (!at(Tok::kRParen)) {
      do {
        args.push_back(parse_expr());
      } while (accept(Tok::kComma));
    }
    close(Tok::kRParen);
    return args;
  }

  ast::ExprPtr make(ast::ExprKind k, ir::SourceLoc l) {
    auto e = std::make_unique<ast::Expr>();
    e->kind = k;
    e->loc = l;
    return e;
  }
  ast::ExprPtr binary(ast::BinOp op, ast::ExprPtr a, ast::ExprPtr b) {
    auto e = make(ast::ExprKind::kBinary, a->loc);
    e->bin = op;
    uint32_t end = b->loc.offset + b->loc.length;
    e->loc.length = end > a->loc.offset ? end - a->loc.offset : 1;
    e->kids.push_back(std::move(a));
    e->kids.push_back(std::move(b));
    return e;
  }

 public:
  ast::ExprPtr parse_expr() {
    auto e = parse_and();
    while (at(Tok::kOr)) {
      advance();
      e = binary(ast::BinOp::kOr, std::move(e), parse_and());
    }
    return e;
  }

 private:
  ast::ExprPtr parse_and() {
    auto e = parse_not();
    while (at(Tok::kAnd)) {
      advance();
      e = binary(ast::BinOp::kAnd, std::move(e), parse_not());
    }
    return e;
  }
  ast::ExprPtr parse_not() {
    if (at(Tok::kNot)) {
      DepthGuard g(*this);
      auto e = make(ast::ExprKind::kUnary, loc_of(advance()));
      e->un = ast::UnOp::kNot;
      auto operand = parse_not();
      e->loc = span(e->loc);
      e->kids.push_back(std::move(operand));
      return e;
    }
    return parse_cmp();
  }
  ast::ExprPtr parse_cmp() {
    auto e = parse_additive();
    for (;;) {
      ast::BinOp op;
      switch (cur().kind) {
        case Tok::kEqEq: op = ast::BinOp::kEq; break;
        case Tok::kNe: op = ast::BinOp::kNe; break;
        case Tok::kLt: op = ast::BinOp::kLt; break;
        case Tok::kLe: op = ast::BinOp::kLe; break;
        case Tok::kGt: op = ast::BinOp::kGt; break;
        case Tok::kGe: op = ast::BinOp::kGe; break;
        case Tok::kIn: op = ast::BinOp::kIn; break;
        case Tok::kNot:
          if (peek().kind != Tok::kIn) return e;
          advance();
          op = ast::BinOp::kNotIn;
          break;
        case Tok::kAssign:
          diags_.report(DiagKind::Expected, loc_of(cur()),
                        {"'==' to compare (a single '=' gives a literal its value)", "'='"});
          throw SyntaxError{};
        default: return e;
      }
      advance();
      e = binary(op, std::move(e), parse_additive());
    }
  }
  ast::ExprPtr parse_additive() {
    auto e = parse_mul();
    while (at(Tok::kPlus) || at(Tok::kMinus)) {
      auto op = advance().kind == Tok::kPlus ? ast::BinOp::kAdd : ast::BinOp::kSub;
      e = binary(op, std::move(e), parse_mul());
    }
    return e;
  }
  ast::ExprPtr parse_mul() {
    auto e = parse_unary();
    while (at(Tok::kStar) || at(Tok::kSlash)) {
      auto op = advance().kind == Tok::kStar ? ast::BinOp::kMul : ast::BinOp::kDiv;
      e = binary(op, std::move(e), parse_unary());
    }
    return e;
  }
  ast::ExprPtr parse_unary() {
    if (at(Tok::kMinus)) {
      DepthGuard g(*this);
      auto e = make(ast::ExprKind::kUnary, loc_of(advance()));
      e->un = ast::UnOp::kNeg;
      auto operand = parse_unary();
      e->loc = span(e->loc);
      e->kids.push_back(std::move(operand));
      return e;
    }
    return parse_atom();
  }
  ast::ExprPtr parse_atom() {
    const Token& t = cur();
    ir::SourceLoc l = loc_of(t);
    switch (t.kind) {
      case Tok::kInt: {
        auto e = make(ast::ExprKind::kInt, l);
        e->ival = t.ival;
        e->rval = t.rval;
        advance();
        return e;
      }
      case Tok::kReal: {
        auto e = make(ast::ExprKind::kReal, l);
        e->rval = t.rval;
        advance();
        return e;
      }
      case Tok::kString: {
        auto e = make(ast::ExprKind::kString, l);
        e->name = t.text;
        advance();
        return e;
      }
      case Tok::kTrue:
      case Tok::kFalse: {
        auto e = make(ast::ExprKind::kBool, l);
        e->bval = t.kind == Tok::kTrue;
        advance();
        return e;
      }
      case Tok::kNothing: advance(); return make(ast::ExprKind::kNothing, l);
      case Tok::kStart: advance(); return make(ast::ExprKind::kStart, l);
      case Tok::kGoal: advance(); return make(ast::ExprKind::kGoal, l);
      case Tok::kHome: advance(); return make(ast::ExprKind::kHome, l);
      case Tok::kObjects: {
        advance();
        auto e = make(ast::ExprKind::kObjects, l);
        open(Tok::kLParen, expect(Tok::kLParen));
        auto [n, nl] = expect_name("a type");
        e->name = n;
        e->name_loc = nl;
        close(Tok::kRParen);
        e->loc = span(l);
        return e;
      }
      case Tok::kIdent: {
        advance();
        if (at(Tok::kLParen)) {
          auto e = make(ast::ExprKind::kCall, l);
          e->name = t.text;
          e->name_loc = l;
          e->kids = parse_args();
          e->loc = span(l);
          return e;
        }
        auto e = make(ast::ExprKind::kName, l);
        e->name = t.text;
        e->name_loc = l;
        return e;
      }
      case Tok::kLParen: {
        DepthGuard g(*this);
        open(Tok::kLParen, advance());
        auto e = parse_expr();
        close(Tok::kRParen);
        return e;
      }
      case Tok::kLBrace: return parse_braced();
      default:
        if (is_reserved(t.kind)) error_expected("an expression");
        error_expected("an expression");
    }
  }
  // { } , { a, b }, or { E for F(args) [= V] in goal|start [if COND] }
  ast::ExprPtr parse_braced() {
    DepthGuard g(*this);
    const Token& lb = advance();
    open(Tok::kLBrace, lb);
    ir::SourceLoc l = loc_of(lb);
    auto e = make(ast::ExprKind::kSetLit, l);
    if (accept(Tok::kRBrace)) {
      open_.pop_back();
      e->loc = span(l);
      return e;
    }
    auto first = parse_expr();
    if (accept(Tok::kFor)) {
      e->kind = ast::ExprKind::kCompr;
      e->elem = std::move(first);
      auto [f, fl] = expect_name("a fluent");
      e->name = f;
      e->name_loc = fl;
      e->pattern_args = parse_args();
      if (accept(Tok::kAssign)) e->pattern_value = parse_additive();
      expect(Tok::kIn);
      if (accept(Tok::kStart))
        e->from_start = true;
      else
        expect(Tok::kGoal);
      if (at_ident("if")) {
        advance();
        e->cond = parse_expr();
      }
      close(Tok::kRBrace);
      e->loc = span(l);
      return e;
    }
    e->kids.push_back(std::move(first));
    while (accept(Tok::kComma)) e->kids.push_back(parse_expr());
    close(Tok::kRBrace);
    e->loc = span(l);
    return e;
  }

  // ---- problems ----
  void parse_problem(ast::Problem& p) {
    p.loc = loc_of(advance());
    auto [name, l] = expect_name("the problem's name");
    p.name = name;
    p.name_loc = l;
    expect(Tok::kFor);
    auto [dn, dl] = expect_name("the domain's name");
    p.domain = dn;
    p.domain_loc = dl;
    while (!at(Tok::kEof) && !saturated()) {
      try {
        if (at_ident("object")) {
          parse_objects(p);
        } else if (at(Tok::kWorld)) {
          parse_world(p);
        } else if (at(Tok::kInit)) {
          advance();
          parse_literal_list(p.init);
        } else if (at(Tok::kGoal)) {
          advance();
          parse_literal_list(p.goal);
        } else if (at(Tok::kImport) || at(Tok::kType) || at(Tok::kFluent) || at(Tok::kOperator) ||
                   at(Tok::kConflict)) {
          diags_.report(DiagKind::Expected, loc_of(cur()),
                        {"a problem statement (object, world, init, goal)",
                         describe(cur()) + ", which belongs in a domain file"});
          advance();
          sync_top();
        } else {
          error_expected("'object', 'world', 'init' or 'goal'");
        }
      } catch (const SyntaxError&) {
        if (!at_top_starter()) advance();
        sync_top();
      }
    }
  }

  // The limit reached in a long list: E0811, and the file is given up.
  void check_deadline() {
    if (!deadline_.passed()) return;
    diags_.report_limit(deadline_, "reading " + path_);
    throw Abort{};
  }

  void parse_literal_list(std::vector<ast::Literal>& out) {
    do {
      check_deadline();
      out.push_back(parse_literal());
    } while (accept(Tok::kComma) || accept(Tok::kAnd));
  }

  void parse_objects(ast::Problem& p) {
    ast::ObjectDecl d;
    d.loc = loc_of(advance());
    do {
      // A reserved word in the list is reported and skipped: the other names
      // are still declared, so their uses give no cascade of unknown names.
      if (is_reserved(cur().kind) && (peek().kind == Tok::kComma || peek().kind == Tok::kColon)) {
        diags_.report(DiagKind::ReservedName, loc_of(cur()), {cur().text});
        advance();
        continue;
      }
      check_deadline();  // 200,000 names take a tenth of a second
      auto [n, l] = expect_name("an object name");
      d.names.emplace_back(n, l);
    } while (accept(Tok::kComma));
    expect(Tok::kColon);
    d.type = parse_type();
    p.objects.push_back(std::move(d));
  }

  ast::Number parse_number() {
    ir::SourceLoc l = loc_of(cur());
    bool neg = accept(Tok::kMinus);
    if (!at(Tok::kInt) && !at(Tok::kReal)) error_expected("a number");
    const Token& t = advance();
    double v = t.rval;
    return ast::Number{neg ? -v : v, span(l), t.out_of_range};
  }

  ast::PointExpr parse_point() {
    ast::PointExpr pt;
    ir::SourceLoc l = loc_of(cur());
    open(Tok::kLParen, expect(Tok::kLParen));
    pt.x = parse_number();
    expect(Tok::kComma);
    pt.y = parse_number();
    close(Tok::kRParen);
    pt.loc = span(l);
    return pt;
  }

  ast::PoseExpr parse_pose() {
    ast::PoseExpr ps;
    ir::SourceLoc l = loc_of(cur());
    open(Tok::kLParen, expect(Tok::kLParen));
    ps.x = parse_number();
    expect(Tok::kComma);
    ps.y = parse_number();
    if (accept(Tok::kComma)) {
      ps.theta = parse_number();
      ps.has_theta = true;
    }
    close(Tok::kRParen);
    ps.loc = span(l);
    return ps;
  }

  // An AREA (rect | polygon) or a SHAPE (box | polygon).
  ast::ShapeExpr parse_shape(bool area) {
    ast::ShapeExpr s;
    ir::SourceLoc l = loc_of(cur());
    std::string expected = area ? "rect(...) or polygon(...)" : "box(...) or polygon(...)";
    if (!at(Tok::kIdent)) error_expected(expected);
    std::string kind = cur().text;
    if (kind == "polygon") {
      s.kind = ast::ShapeExpr::kPolygon;
      advance();
      open(Tok::kLParen, expect(Tok::kLParen));
      do {
        s.points.push_back(parse_point());
      } while (accept(Tok::kComma));
      close(Tok::kRParen);
    } else if ((area && kind == "rect") || (!area && kind == "box")) {
      s.kind = area ? ast::ShapeExpr::kRect : ast::ShapeExpr::kBox;
      advance();
      open(Tok::kLParen, expect(Tok::kLParen));
      size_t want = area ? 4 : 2;
      for (size_t i = 0; i < want; ++i) {
        if (i) expect(Tok::kComma);
        s.nums.push_back(parse_number());
      }
      close(Tok::kRParen);
    } else {
      diags_.report(DiagKind::BadShape, loc_of(cur()), {area ? "area" : "shape", kind, expected});
      throw SyntaxError{};
    }
    s.loc = span(l);
    return s;
  }

  void expect_at() {
    if (!at_ident("at")) error_expected("'at'");
    advance();
  }

  void parse_world(ast::Problem& p) {
    p.has_world = true;
    p.world_loc = loc_of(advance());
    const Token& lb = expect(Tok::kLBrace);
    ir::SourceLoc body = loc_of(lb);
    while (!accept(Tok::kRBrace)) {
      if (at(Tok::kEof) || saturated() || at(Tok::kInit) || at(Tok::kGoal)) {
        if (!saturated()) diags_.report(DiagKind::Unclosed, body, {"{"});
        return;
      }
      try {
        open_.clear();
        parse_world_item(p);
      } catch (const SyntaxError&) {
        // Skip to the next line that starts a statement.
        advance();
        while (!at(Tok::kEof) && !at(Tok::kRBrace) && cur().newlines_before == 0) advance();
      }
    }
  }

  void parse_world_item(ast::Problem& p) {
    ast::WorldItem w;
    w.loc = loc_of(cur());
    if (at(Tok::kHome)) {
      advance();
      w.kind = ast::WorldItem::kHome;
      w.pose = parse_pose();
    } else if (at_ident("workspace")) {
      advance();
      w.kind = ast::WorldItem::kWorkspace;
      w.shape = parse_shape(true);
    } else if (at_ident("robot")) {
      advance();
      w.kind = ast::WorldItem::kRobot;
      w.shape = parse_shape(false);
      expect_at();
      w.pose = parse_pose();
    } else if (at_ident("region")) {
      advance();
      w.kind = ast::WorldItem::kRegion;
      auto [n, l] = expect_name("a region name");
      w.name = n;
      w.name_loc = l;
      expect(Tok::kAssign);
      w.shape = parse_shape(true);
    } else if (at_ident("obstacle")) {
      advance();
      w.kind = ast::WorldItem::kObstacle;
      w.shape = parse_shape(true);
    } else if (at_ident("body")) {
      advance();
      w.kind = ast::WorldItem::kBody;
      auto [n, l] = expect_name("an object name");
      w.name = n;
      w.name_loc = l;
      w.shape = parse_shape(false);
      expect_at();
      parse_body_pose(w);
    } else if (at_ident("sensor")) {
      advance();
      w.kind = ast::WorldItem::kSensor;
      parse_sensor(w);
    } else if (at_ident("grasp")) {
      advance();
      w.kind = ast::WorldItem::kGraspTolerance;
      if (!at_ident("tolerance")) error_expected("'tolerance'");
      advance();
      w.settings.emplace_back("tolerance", parse_number());
    } else if (at_ident("confidence")) {
      advance();
      w.kind = ast::WorldItem::kConfidence;
      w.settings.emplace_back("confidence", parse_number());
    } else if (at(Tok::kIdent)) {
      diags_.report(DiagKind::UnknownWorldItem, loc_of(cur()), {clip(cur().text)});
      throw SyntaxError{};
    } else {
      error_expected("a world statement or '}'");
    }
    w.loc = span(w.loc);
    p.world.push_back(std::move(w));
  }

  // A body's pose: `POSE`, `POSE sigma S`, or a discrete prior `{POSE: P, ...}`.
  void parse_body_pose(ast::WorldItem& w) {
    if (!at(Tok::kLBrace)) {
      w.pose = parse_pose();
      if (at_ident("sigma")) {
        advance();
        w.has_sigma = true;
        w.sigma = parse_number();
        if (at_ident("sigma")) {
          diags_.report(DiagKind::DuplicateWorld, loc_of(cur()),
                        {"the body's 'sigma' is given more than once"});
          throw SyntaxError{};
        }
      }
      return;
    }
    ir::SourceLoc l = loc_of(cur());
    open(Tok::kLBrace, advance());
    do {
      ast::PriorPose c;
      c.pose = parse_pose();
      expect(Tok::kColon);
      c.p = parse_number();
      w.prior.push_back(c);
    } while (accept(Tok::kComma));
    close(Tok::kRBrace);
    w.prior_loc = span(l);
    w.pose = w.prior.front().pose;
    if (at_ident("sigma")) {
      diags_.report(DiagKind::BadBelief, loc_of(cur()),
                    {"a discrete prior's poses are exact: 'sigma' applies to one pose, `at POSE sigma S`"});
      throw SyntaxError{};
    }
  }

  // `sensor` followed by any of `range R`, `noise N`, `miss M`, each once.
  void parse_sensor(ast::WorldItem& w) {
    while (at_ident("range") || at_ident("noise") || at_ident("miss")) {
      std::string key = advance().text;
      for (const auto& [k, v] : w.settings) {
        if (k == key) {
          diags_.report(DiagKind::DuplicateWorld, loc_of(toks_[pos_ - 1]),
                        {"the sensor's '" + key + "' is given more than once"});
        }
      }
      w.settings.emplace_back(key, parse_number());
    }
    if (w.settings.empty()) error_expected("'range', 'noise' or 'miss'");
  }

  uint32_t file_;
  const std::string& path_;
  DiagEngine& diags_;
  ir::Deadline deadline_;
  Tokens toks_;
  size_t pos_ = 0;
  int depth_ = 0;
  std::vector<std::pair<Tok, ir::SourceLoc>> open_;  // unclosed brackets, for EOF errors
};

}  // namespace

ast::File parse_file(const SourceManager& sm, uint32_t file, DiagEngine& diags,
                     std::chrono::steady_clock::time_point deadline) {
  Parser p(sm, file, diags, ir::Deadline(deadline));
  return p.run();
}

}  // namespace hpn::frontend
