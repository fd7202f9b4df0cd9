// `hpn lsp`: the language server (lsp/server.h) on stdin and stdout.
#include <malloc.h>

#include <iostream>

#include "cli/commands.h"
#include "lsp/server.h"

namespace hpn::cli {

int run_lsp(const Context& ctx) {
  std::ios::sync_with_stdio(false);
  // Each change rebuilds a compilation and its index and frees the last: keep
  // that memory in the process (no mmap and munmap per large vector), since
  // page faults on fresh pages cost more than the work on a large domain.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  return lsp::run_server(std::cin, std::cout, ctx.stdlib_dir);
}

}  // namespace hpn::cli
