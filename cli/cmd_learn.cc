// `hpn learn FILE.jsonl... -o learned.hpn`: a .hpn domain learned from the
// transitions `hpn record` wrote (learn/learner.h), in `hpn fmt`'s layout,
// checked by compiling it before it is written.
#include <algorithm>
#include <fstream>
#include <iostream>

#include "cli/commands.h"
#include "driver/pipeline.h"
#include "learn/learner.h"

namespace hpn::cli {

int run_learn(const Context& ctx, const LearnOptions& o) {
  frontend::DiagEngine diags;
  if (!driver::inputs_readable(o.files, diags)) {
    std::cerr << diags.render_text(frontend::SourceManager{});
    return kExitInputError;
  }
  learn::Records records;
  frontend::SourceManager sm;
  auto bad = [&](const std::string& what) {
    diags.report(frontend::DiagKind::BadRecord, ir::SourceLoc::nowhere(), {what});
    std::cerr << diags.render_text(sm);
    return kExitInputError;
  };
  for (const auto& f : o.files) {
    uint32_t file = 0;
    std::string read_error;
    if (!sm.load(f, &file, &read_error)) {
      diags.report(frontend::DiagKind::CannotRead, ir::SourceLoc::nowhere(), {f, read_error});
      std::cerr << diags.render_text(sm);
      return kExitInputError;
    }
    const frontend::SourceFile& src = sm.file(file);
    learn::RecordError e;
    if (!learn::read_records(f, src.text, &records, &e)) {
      // At the line and column, with the line and a caret.
      uint32_t line = static_cast<uint32_t>(std::min(e.line, src.line_starts.size()));
      uint32_t start = line ? src.line_starts[line - 1] : 0;
      uint32_t offset = std::min<uint32_t>(start + static_cast<uint32_t>(e.col - 1),
                                           static_cast<uint32_t>(src.text.size()));
      diags.report(frontend::DiagKind::BadRecord, ir::SourceLoc::make(file, offset, 1), {e.message});
      std::cerr << diags.render_text(sm);
      return kExitInputError;
    }
  }
  if (records.skipped_transitions)
    std::cerr << "hpn: left out " << ir::count_of(records.skipped_transitions, "transition")
              << " whose primitive takes a pose, region or path (hpn learn learns symbolic operators)\n";
  if (records.transitions.empty()) return bad("the records hold no transitions to learn from");
  learn::LearnSettings s;
  if (!o.name.empty() && (!learn::is_identifier(o.name) || o.name == "domain" || o.name == "problem")) {
    diags.report(frontend::DiagKind::Usage, ir::SourceLoc::nowhere(),
                 {"--name '" + o.name + "' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)"});
    std::cerr << diags.render_text(sm);
    return kExitUsage;
  }
  s.name = o.name;
  s.holdout = o.holdout;
  s.levels = o.levels;
  learn::LearnedDomain d;
  std::string error;
  if (!learn::learn_domain(records, s, &d, &error)) return bad(error);
  std::string text = learn::write_domain(d);
  // What is written must compile: a learned domain is a normal one.
  driver::Pipeline check(ctx.stdlib_dir);
  if (!check.load_text(text, ""))
    return bad("the learned domain does not compile (a bug):\n" + check.errors());
  if (o.out.empty() || o.out == "-") {
    std::cout << text;
  } else {
    std::ofstream out(o.out);
    out << text;
    if (!out) {
      diags.report(frontend::DiagKind::CannotWrite, ir::SourceLoc::nowhere(), {o.out, ""});
      std::cerr << diags.render_text(frontend::SourceManager{});
      return kExitInputError;
    }
    size_t written = 0, idle = 0;
    for (const auto& op : d.operators) {
      written += op.effects.size();
      idle += op.effects.empty();
    }
    std::cerr << "learned " << ir::count_of(written, "operator") << " from "
              << ir::count_of(d.operators.size(), "cluster") << " of "
              << ir::count_of(d.transitions, "transition");
    if (idle)
      std::cerr << " (" << ir::count_of(idle, "cluster") << " changed nothing, and gives no operator)";
    std::cerr << " into " << o.out << "\n";
  }
  return kExitOk;
}

}  // namespace hpn::cli
