// `hpn learn FILE.jsonl... -o learned.hpn`: a .hpn domain learned from the
// transitions `hpn record` wrote (learn/learner.h), in `hpn fmt`'s layout,
// checked by compiling it before it is written.
#include <fstream>
#include <iostream>
#include <sstream>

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
  auto bad = [&](const std::string& what) {
    diags.report(frontend::DiagKind::BadRecord, ir::SourceLoc::nowhere(), {what});
    std::cerr << diags.render_text(frontend::SourceManager{});
    return kExitInputError;
  };
  for (const auto& f : o.files) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    std::string error;
    if (!learn::read_records(f, text.str(), &records, &error)) return bad(error);
  }
  if (records.transitions.empty()) return bad("the records hold no transitions to learn from");
  learn::LearnSettings s;
  s.name = o.name;
  s.holdout = o.holdout;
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
    std::cerr << "learned " << ir::count_of(d.operators.size(), "operator cluster") << " from "
              << ir::count_of(d.transitions, "transition") << " into " << o.out << "\n";
  }
  return kExitOk;
}

}  // namespace hpn::cli
