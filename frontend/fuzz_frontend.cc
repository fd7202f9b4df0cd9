// libFuzzer target for the front end: any bytes, as a domain alone, as a
// problem of a fixed domain, and through the formatter. Whatever the input,
// the front end must answer with diagnostics: no crash, hang or leak.
// Built and run by scripts/fuzz.sh.
#include <cstdint>
#include <string>

#include "frontend/compile.h"
#include "frontend/format.h"
#include "frontend/lint.h"

namespace {
const char* kDomain = R"(domain d
type Object
fluent Holding(): Object?
fluent Clean(o: Object): bool
fluent In(o: Object, r: region): bool = test in_region
conflict Holding() = O, In(O, R)
operator Wash(O: Object) achieves Clean(O) {
  exists L in { location(O, start), suggest_parking(O, {}, start) }
  pre 0: Holding() = nothing
  pre 1: In(O, L)
  prim wash(O)
}
)";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  {
    hpn::frontend::Compilation c("");
    if (c.compile_text(text, "")) hpn::frontend::lint_module(c.module(), c.diags());
    c.diags().sort();
    (void)c.diags().render_text(c.sources());
    (void)c.diags().render_json(c.sources());
  }
  {
    hpn::frontend::Compilation c("");
    if (c.compile_text(kDomain, text)) hpn::frontend::lint_module(c.module(), c.diags());
    (void)c.diags().render_text(c.sources());
  }
  {
    hpn::frontend::SourceManager sm;
    hpn::frontend::DiagEngine d;
    uint32_t f = sm.add("f.hpn", text);
    std::string out;
    if (hpn::frontend::format_source(sm, f, d, &out)) {
      // Formatting is idempotent.
      hpn::frontend::SourceManager sm2;
      uint32_t g = sm2.add("g.hpn", out);
      std::string again;
      if (!hpn::frontend::format_source(sm2, g, d, &again) || again != out) __builtin_trap();
    }
  }
  return 0;
}
