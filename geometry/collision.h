// Collision and distance queries with FCL. Polygons become convex prisms
// (a convex polygon is one piece, any other is triangulated); a scene holds
// fixed pieces with integer owner ids; a footprint is a moving set of pieces
// (the robot, and the body it carries) placed at an SE(2) pose. Collision
// uses FCL's libccd solver (its penetration depths are right for convex
// prisms, GST_INDEP's were not); distance uses GST_INDEP (exact on boxes,
// where libccd was off). FCL types stay in collision.cc.
#pragma once
#include <memory>
#include <vector>

#include "geometry/types.h"

namespace hpn::geometry {

class Footprint {
 public:
  Footprint();
  explicit Footprint(const std::vector<Polygon2>& parts);  // in the moving frame
  ~Footprint();
  Footprint(const Footprint&);
  Footprint& operator=(const Footprint&);
  const std::vector<Polygon2>& pieces() const;
  // The pieces in world coordinates at `pose`.
  std::vector<Polygon2> at(const Pose2& pose) const;

 private:
  friend class CollisionScene;
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

class CollisionScene {
 public:
  CollisionScene();
  ~CollisionScene();
  CollisionScene(const CollisionScene&) = delete;
  CollisionScene& operator=(const CollisionScene&) = delete;

  // A fixed polygon in world coordinates, owned by `id` (several may share one).
  void add(int id, const Polygon2& polygon);
  void remove(int id);
  // Does the footprint at `pose` overlap (penetrate, not merely touch) any piece
  // whose owner is not in `ignore`? Contacts within 1e-9 m do not count.
  bool collides(const Footprint& fp, const Pose2& pose, const std::vector<int>& ignore = {}) const;
  // The owner of one piece the footprint overlaps, or -1.
  int first_collision(const Footprint& fp, const Pose2& pose, const std::vector<int>& ignore = {}) const;
  // Every owner the footprint overlaps (outside `ignore`), each once, in the
  // order first_collision meets them.
  std::vector<int> collisions(const Footprint& fp, const Pose2& pose, std::vector<int> ignore = {}) const;
  // Smallest distance from the footprint at `pose` to a piece not in `ignore` (0 on contact).
  double distance(const Footprint& fp, const Pose2& pose, const std::vector<int>& ignore = {}) const;
  size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hpn::geometry
