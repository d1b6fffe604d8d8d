// Robot footprint models (plain geometry; collision/ builds its scene around
// them) as convex shapes in the robot frame: point, circle, two circles (their
// union), line (a segment) and convex polygon. A non-convex or
// self-intersecting polygon is rejected when the problem is read
// (core/json_io.cc), not decomposed.
#ifndef TEBVS_CORE_FOOTPRINT_H_
#define TEBVS_CORE_FOOTPRINT_H_

#include <vector>

#include "tebvs/core/geometry.h"
#include "tebvs/core/options.h"

namespace tebvs {

struct Footprint {
  std::vector<ConvexShape> parts;  // the footprint is their union
  double bounding_radius = 0.0;    // around the robot frame's origin

  static Footprint From(const FootprintSpec& spec);
  // Signed distance of the footprint at `pose` to `obstacle`: the minimum over
  // the parts.
  template <typename T>
  T SignedDistanceTo(const T* pose, const ConvexShape& obstacle) const {
    T best = SignedDistance(pose, parts[0], obstacle);
    for (size_t i = 1; i < parts.size(); ++i) {
      const T d = SignedDistance(pose, parts[i], obstacle);
      if (d < best) best = d;
    }
    return best;
  }
  // The same with witness points (core/geometry.h), from the nearest part.
  DistanceResult SignedDistanceWithWitness(const Pose2& pose,
                                           const ConvexShape& obstacle) const;
};

}  // namespace tebvs

#endif  // TEBVS_CORE_FOOTPRINT_H_
