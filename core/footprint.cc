// Footprint shapes from the problem's footprint spec.
#include "core/footprint.h"

#include <algorithm>

namespace tebvs {

Footprint Footprint::From(const FootprintSpec& f) {
  Footprint out;
  switch (f.type) {
    case FootprintSpec::Type::kPoint:
      out.parts.push_back({{{0.0, 0.0}}, 0.0});
      break;
    case FootprintSpec::Type::kCircle:
      out.parts.push_back({{{0.0, 0.0}}, f.radius});
      break;
    case FootprintSpec::Type::kTwoCircles:
      out.parts.push_back({{{f.front_offset, 0.0}}, f.front_radius});
      out.parts.push_back({{{f.rear_offset, 0.0}}, f.rear_radius});
      break;
    case FootprintSpec::Type::kLine:
      out.parts.push_back({{f.line_start, f.line_end}, 0.0});
      break;
    case FootprintSpec::Type::kPolygon: {
      ConvexShape shape;
      if (MakeConvexPolygon(f.vertices, "/robot/footprint/vertices", &shape)
              .ok()) {
        out.parts.push_back(shape);
      } else {
        out.parts.push_back(
            {f.vertices, 0.0});  // validated before; kept as given
      }
      break;
    }
  }
  for (const ConvexShape& s : out.parts) {
    out.bounding_radius = std::max(out.bounding_radius, BoundingRadius(s));
  }
  return out;
}

DistanceResult Footprint::SignedDistanceWithWitness(
    const Pose2& pose, const ConvexShape& obstacle) const {
  DistanceResult best =
      tebvs::SignedDistanceWithWitness(pose, parts[0], obstacle);
  for (size_t i = 1; i < parts.size(); ++i) {
    const DistanceResult d =
        tebvs::SignedDistanceWithWitness(pose, parts[i], obstacle);
    if (d.distance < best.distance) best = d;
  }
  return best;
}

}  // namespace tebvs
