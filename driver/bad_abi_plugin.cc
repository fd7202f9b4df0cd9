// A plugin built for another ABI version, for extensions_test.cc: hpn must
// refuse it before calling anything in it.
#include "driver/hpn_plugin.h"

namespace {
const hpn_plugin kPlugin = {HPN_PLUGIN_ABI + 1, "from the future", 0, nullptr};
}  // namespace

extern "C" const hpn_plugin* hpn_plugin_init(void) { return &kPlugin; }
