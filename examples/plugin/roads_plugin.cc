// An example hpn plugin (docs/extending.md): the road network of six towns,
// as a test (is there an open road?), a function (its length in km), a
// suggester (the towns with an open road to a town, nearest first) and a
// primitive (drive a road), over the C ABI of <hpn/plugin.h>. The bridge
// between bexley and corfe is closed: the first drive over it is refused,
// after which the plugin knows the road is shut and says so, and HPN replans.
#include <hpn/plugin.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct Town {
  const char* name;
  double x, y;  // km
};

const Town kTowns[] = {{"ashby", 0, 0},      {"bexley", 30, 5}, {"corfe", 60, 0},
                       {"dunmore", 30, -25}, {"eldon", 90, 10}, {"fairlie", 60, -30}};
const int kRoads[][2] = {{0, 1}, {1, 2}, {2, 4}, {0, 3}, {3, 5}, {5, 4}, {3, 2}, {1, 3}};
const int kBridge[2] = {1, 2};  // bexley - corfe: closed, which nobody knows until they try
bool bridge_known_closed = false;

int town(const hpn_value& v) {
  if (v.kind != HPN_ENTITY || !v.s) return -1;
  for (int i = 0; i < 6; ++i) {
    if (std::strcmp(kTowns[i].name, v.s) == 0) return i;
  }
  return -1;
}

bool is_bridge(int a, int b) { return std::min(a, b) == kBridge[0] && std::max(a, b) == kBridge[1]; }

bool open_road(int a, int b) {
  for (const auto& r : kRoads) {
    if ((r[0] == a && r[1] == b) || (r[0] == b && r[1] == a))
      return !(is_bridge(a, b) && bridge_known_closed);
  }
  return false;
}

double km(int a, int b) { return std::hypot(kTowns[a].x - kTowns[b].x, kTowns[a].y - kTowns[b].y); }

// Both arguments must be towns of the map; else the call fails with a message.
bool two_towns(const hpn_host* h, hpn_answer* out, const hpn_value* args, size_t n, int* a, int* b) {
  *a = n > 0 ? town(args[0]) : -1;
  *b = n > 1 ? town(args[1]) : -1;
  if (*a >= 0 && *b >= 0) return true;
  std::string which =
      *a < 0 ? (n > 0 && args[0].s ? args[0].s : "?") : (n > 1 && args[1].s ? args[1].s : "?");
  h->fail(out, ("'" + which + "' is not a town on the map").c_str());
  return false;
}

void road(const hpn_host* h, hpn_answer* out, const hpn_value* args, size_t n, void*) {
  int a = 0, b = 0;
  if (two_towns(h, out, args, n, &a, &b)) h->put_bool(out, open_road(a, b));
}

void road_km(const hpn_host* h, hpn_answer* out, const hpn_value* args, size_t n, void*) {
  int a = 0, b = 0;
  if (two_towns(h, out, args, n, &a, &b)) h->put_real(out, std::round(km(a, b) * 10) / 10);
}

void neighbours(const hpn_host* h, hpn_answer* out, const hpn_value* args, size_t n, void*) {
  int b = n > 0 ? town(args[0]) : -1;
  if (b < 0) return h->fail(out, "the argument is not a town on the map");
  std::vector<int> near;
  for (int a = 0; a < 6; ++a) {
    if (a != b && open_road(a, b)) near.push_back(a);
  }
  std::stable_sort(near.begin(), near.end(), [b](int x, int y) { return km(x, b) < km(y, b); });
  h->begin_seq(out);
  for (int a : near) h->put_entity(out, kTowns[a].name);
  h->end_seq(out);
}

void drive(const hpn_host* h, hpn_answer* out, const hpn_value* args, size_t n, void*) {
  int a = 0, b = 0;
  if (!two_towns(h, out, args, n, &a, &b)) return;
  if (is_bridge(a, b)) {
    bridge_known_closed = true;
    return h->fail(out, "the bridge between bexley and corfe is closed");
  }
  if (!open_road(a, b)) h->fail(out, "there is no road between these towns");
}

const hpn_builtin_def kBuiltins[] = {
    {"road", "test", "(a: Town, b: Town): bool", road, nullptr},
    {"road_km", "function", "(a: Town, b: Town): real", road_km, nullptr},
    {"neighbours", "suggester", "(b: Town): seq<Town>", neighbours, nullptr},
    {"drive", "primitive", "(from: Town, to: Town)", drive, nullptr},
};

const hpn_plugin kPlugin = {HPN_PLUGIN_ABI, "roads", sizeof kBuiltins / sizeof kBuiltins[0], kBuiltins};

}  // namespace

extern "C" const hpn_plugin* hpn_plugin_init(void) { return &kPlugin; }
