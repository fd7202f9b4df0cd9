// The suggesters of the geometric world (docs/builtins.md): a few
// deterministic candidates each, best first, as handles into the scene's
// arenas. Placements and parking places come from free space tested point
// by point (geo_place.cc, geo_suggest.cc), paths from OMPL (geo_paths.cc),
// where to look from the belief (geo_looks.cc). Each reads the scene, the
// cache and the belief state, adds the regions and paths it hands out to
// the scene's arenas, and says why when it finds nothing (empty_reason).
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "geometry/motion.h"
#include "stdlib/geo_belief_state.h"
#include "stdlib/geo_cache.h"
#include "stdlib/geo_scene.h"

namespace hpn::stdlib {

class Suggesters {
 public:
  Suggesters(Scene& scene, GeoCache& cache, const BeliefState& beliefs)
      : s_(scene), cache_(cache), bs_(beliefs) {}

  std::vector<uint32_t> suggest_placements(int o, uint32_t region);
  // Where o may be picked from: its footprint now (unless held); for a flat
  // PLAN call also suggest_placements' answers in every named region.
  std::vector<uint32_t> suggest_sources(int o, bool flat);
  // The same, overlapping none of `avoid`: places in a region that leave
  // room for what the goal still needs (nothing when avoid is empty).
  std::vector<uint32_t> suggest_placements_avoiding(int o, uint32_t region,
                                                    const std::vector<uint32_t>& avoid);
  // Inside the union of `within` when it is given.
  std::vector<uint32_t> suggest_parking(int o, const std::vector<uint32_t>& avoid,
                                        const std::vector<uint32_t>* within = nullptr);
  std::vector<uint32_t> suggest_paths(int o, uint32_t to);
  std::vector<uint32_t> suggest_looks(int o, uint32_t region);
  std::vector<uint32_t> suggest_looks_away(int o, uint32_t region);
  // Why the last suggester call returned nothing ("" when it returned
  // something): the reason an explanation quotes. A call of the world
  // clears it first; the world says why for the arguments it refuses.
  const std::string& empty_reason() const { return empty_reason_; }
  void set_empty_reason(std::string why) { empty_reason_ = std::move(why); }
  // For each body q whose path, planned so far, crosses a body p that needs
  // q moved first (p's grasp or p's path meets q: each in the other's way),
  // plans q's path again round p alone and hands that one out from now on.
  // True if one was (World::offer_alternatives).
  bool break_cycles();
  // Plans the pick path of every body that is down in one order of moving
  // them, outside in: round after round, each body the robot carrying it
  // reaches from home past the fixed obstacles and every body not yet in
  // the order (geo_order.cc). Each path so crosses only bodies moved before
  // its own; bodies never reached keep theirs. Hands those paths out from
  // now on; once per scene version. Returns the bodies planned, in order.
  std::vector<int> plan_in_moving_order();

  // Grid points of `free`, spread apart, where the robot carrying a body
  // fits standing at its grip, nearest `near` first (then by position, for
  // determinism). A free region too thin for the grid (a degenerate fit
  // grown by the boundary tolerance) gives points from its own geometry.
  std::vector<Vec2> pick_points(const Region& free, const Vec2& near, double spacing, size_t count,
                                const Footprint& carrying);

 private:
  // What pick_points leaves out: regions, and the regions `avoid` grown by
  // body `body` at `theta` (as grown_parts); nothing is merged with anything
  // else.
  struct Excluded {
    std::vector<const Region*> regions;
    int body = -1;
    double theta = 0;
    std::vector<uint32_t> avoid;
  };
  // The same best first by `cost`, with the robot standing at `robot_at`
  // from the point, over free minus the union of `exclude`, never computed.
  std::vector<Vec2> pick_points(const Region& free, const std::function<double(const Vec2&)>& cost,
                                double spacing, size_t count, const Footprint& carrying);
  std::vector<Vec2> pick_points(const Region& free, const Excluded& exclude,
                                const std::function<double(const Vec2&)>& cost, double spacing, size_t count,
                                const Footprint& carrying, const Pose2& robot_at);
  // Orientations to try for body o in `area`: its current one first, then
  // those that lay one of its edges along one of the area's edges, then its
  // quarter turns (docs/builtins.md, "Orientations").
  std::vector<double> orientations(int o, const Region& area) const;
  // Placements of o at orientation theta inside `inside` (geo_place.cc),
  // best first by `cost`. For a placement: clear of the obstacles, those
  // clear of the other bodies first (`clear` of them), then up to one more
  // that is not. For parking: clear of the obstacles, the other bodies and
  // the regions in `avoid`. `stage` says how far the search got.
  struct Found {
    std::vector<Pose2> poses;
    size_t clear = 0;
    int stage = 0;  // 0 nothing inside, 1 none clear of obstacles, 2 none reachable or free, 3 found
  };
  Found placements_at(int o, double theta, const Region& inside, const std::vector<uint32_t>& avoid,
                      bool parking, size_t count, const std::function<double(const Vec2&)>& cost,
                      double spacing);
  // "a (0.5 x 0.5 m) fits no placement inside bin ..." for the furthest stage reached.
  std::string no_fit_reason(int o, const std::string& where, int stage, size_t tried) const;
  // Plans the paths of the other bodies that overlap a region of `avoid`
  // (the ones that are to leave it too), so that parking o keeps off them.
  void plan_leaving_paths(int o, const std::vector<uint32_t>& avoid);
  // A path for o through bodies (`req` planned past the fixed obstacles
  // alone) replaced, where the motion planner finds one, by a path around
  // the bodies ranked after o that it crosses and the bodies that need o
  // moved first (needing: each would stand in the other's way); where it
  // still crosses one of those, that body is held from another side if it
  // can be (regrip), else the path goes round those bodies alone if it can.
  void around_later_bodies(int o, geometry::MotionRequest req, Path2* path);
  // The bodies (but `skip`) the robot carrying `carried` meets along the
  // path, or comes within 5 mm of: all those its swept volume meets. Poses
  // 1 cm and 0.02 rad apart, the footprint kCrossMargin larger: a body the
  // swept volume meets between two poses is met (a square moving 1 cm
  // diagonally leaves slivers under 4 mm deep between its two copies).
  static constexpr double kCrossMargin = 0.005;
  std::vector<int> bodies_crossed(const Path2& path, int carried, std::vector<int> skip = {}) const;
  // The same for footprint `fp` (grown by kCrossMargin by the caller).
  std::vector<int> bodies_crossed(const Path2& path, const Footprint& fp, std::vector<int> skip) const;
  // A path for `req` (from home to grasp body q held by `grip`) past the
  // fixed obstacles and the bodies `left`, crossing as few of the others as
  // a few tries find (geo_order.cc); none if there is none past those.
  static constexpr int kAroundRounds = 4;  // tries around crossed bodies
  std::optional<Path2> crossing_fewest(geometry::MotionRequest req, size_t q, const Pose2& grip,
                                       const std::vector<bool>& left) const;
  // The bodies to move before q, as far as is known: those the robot meets
  // standing to grasp q, and those the path planned to q (if any) crosses.
  std::vector<int> needs_first(size_t q);
  // Holds q from another side, one where the robot meets neither o nor
  // more bodies than needed, when it meets o now and no path uses q's grip.
  bool regrip(int q, int o);
  // Is a path planned for q (but the one to region `but`, when given), so
  // that changing its grip would change where that path leaves q?
  bool grip_in_use(int q, const uint32_t* but = nullptr) const;
  // By body: does it need o moved first, directly or through others? With
  // `through`, also the body through which each needs o (o itself if
  // directly; -1 if not at all).
  std::vector<bool> needing(int o, std::vector<int>* through = nullptr);
  // Is body o uncertain and down, so that there is something to look for?
  // Otherwise empty_reason_ says why not.
  bool may_look_for(int o);
  // One region per mode of o's belief, to look at it: its footprint at the
  // mode grown by three deviations; `none` is the reason when there is none.
  // `away`: the look is planned on not seeing o there.
  std::vector<uint32_t> look_regions(int o, const std::vector<size_t>& modes, const std::string& none,
                                     bool away = false);

  Scene& s_;
  GeoCache& cache_;
  const BeliefState& bs_;
  std::string empty_reason_;
  // needs_first's crossings of each path handle, with the scene version
  // (plus one) they were found in.
  std::map<uint32_t, std::pair<uint64_t, std::vector<int>>> crossed_;
  // The scene version plan_in_moving_order last ran in.
  uint64_t peeled_version_ = UINT64_MAX;
};

}  // namespace hpn::stdlib
