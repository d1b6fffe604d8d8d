// Homotopy signatures of paths among obstacles, after teb_local_planner's
// h_signature.h (Bhattacharya et al.): the H-signature in the complex plane
// for static obstacles, and the space-time signature (teb_local_planner's
// HSignature3d) when an obstacle moves, so that a band that passes in front of
// a moving obstacle and one that waits behind it are different classes.
// Every obstacle counts through one representative point: a point obstacle
// itself, a circle's centre, a segment's midpoint, a polygon's vertex mean,
// and per connected component of occupied map cells the cell run nearest the
// component's centroid (docs/design.md, "Planning in distinctive
// topologies").
#ifndef TEBVS_HOMOTOPY_SIGNATURE_H_
#define TEBVS_HOMOTOPY_SIGNATURE_H_

#include <complex>
#include <vector>

#include "tebvs/core/options.h"
#include "tebvs/core/problem.h"
#include "tebvs/core/se2.h"

namespace tebvs {

class CollisionScene;

// An obstacle as the class planner sees it: its representative point, its
// velocity, and the points of its outline (shape vertices; `radius` around
// them) for placing keypoints beside it.
struct ClassObstacle {
  Vec2 position;
  Vec2 velocity;  // [m/s]
  bool dynamic = false;
  std::vector<Vec2> outline;  // world frame at t = 0; at least `position`
  double radius = 0.0;
};

// The most obstacles a signature takes (the nearest to the start-goal
// segment): the complex H-signature divides by every pair's difference.
inline constexpr int kMaxClassObstacles = 40;

// The representative obstacles of `problem` at t = 0: its obstacles and, from
// `scene` (may be null), the connected components of its map-cell runs; the
// `max_count` nearest to the segment start-goal.
std::vector<ClassObstacle> ClassObstacles(const Problem& problem,
                                          const CollisionScene* scene,
                                          int max_count = kMaxClassObstacles);

struct HomotopySignature {
  bool space_time = false;
  std::complex<double> h;      // complex plane
  std::vector<double> values;  // space-time: one per obstacle
  bool Valid() const;
  // [re, im], or the space-time values: the result JSON's "signature".
  std::vector<double> AsVector() const;
};

// H-signature of the polyline `path` (start first, goal last) among the
// obstacles' representative points, `prescaler` in (0.1, 1]: the sum over
// obstacles of A_l (log|end - o_l| - log|start - o_l| + i winding_l), with
// f0 of degree N - 1 (Bhattacharya et al.). Empty obstacles: 0.
HomotopySignature ComplexSignature(const std::vector<Vec2>& path,
                                   const std::vector<ClassObstacle>& obstacles,
                                   double prescaler);

// ComplexSignature in two steps: the weights A_l of paths from `start` to
// `end` (the same for every such path), then a path's signature with them.
std::vector<std::complex<double>> ComplexWeights(
    const Vec2& start, const Vec2& end,
    const std::vector<ClassObstacle>& obstacles, double prescaler);
HomotopySignature ComplexSignature(
    const std::vector<Vec2>& path, const std::vector<ClassObstacle>& obstacles,
    const std::vector<std::complex<double>>& weights);

// ComplexSignature of many paths through one set of points, all from
// points[start] to points[end] (the exploration's depth-first search): the
// angle of every point about every obstacle computed once, so a path's
// signature costs a sum per obstacle and segment instead of two arc tangents.
// Its signatures equal ComplexSignature's bit for bit: the same terms, added
// in the same order.
class ComplexSignatureTable {
 public:
  ComplexSignatureTable(const std::vector<Vec2>& points, int start, int end,
                        const std::vector<ClassObstacle>& obstacles,
                        const std::vector<std::complex<double>>& weights);
  int num_obstacles() const { return num_obstacles_; }
  // The winding of the segment points[a] -> points[b] about obstacle l as
  // ComplexSignature adds it (0 through the obstacle's point).
  double SegmentWinding(int a, int b, int l) const;
  // The signature of a path from points[start] to points[end] whose windings
  // about the obstacles (each the sum of its segments' SegmentWinding in path
  // order, from 0) are winding[0..num_obstacles()).
  HomotopySignature Signature(const long double* winding) const;

 private:
  int num_obstacles_ = 0;
  std::vector<long double> arg_;  // [point * num_obstacles + l]
  std::vector<char> zero_;        // the point is on the obstacle's point
  std::vector<char> skip_;        // start or end on obstacle l: no term
  std::vector<long double> log_abs_, base_;
  std::vector<std::complex<double>> weights_;
};

// Space-time signature: each obstacle is a line in (x, y, t) from its
// position at t = 0 along its velocity (a vertical line when it stands
// still); the path's value per obstacle is the normalized Biot-Savart
// integral along the path in (x, y, t). `times` are the path's time stamps
// (same size as `path`) or empty: then the path is driven at `speed`.
HomotopySignature SpaceTimeSignature(
    const std::vector<Vec2>& path, const std::vector<double>& times,
    const std::vector<ClassObstacle>& obstacles, double speed);

// The signature the class planner uses: space-time when any obstacle moves,
// complex otherwise.
HomotopySignature PathSignature(const std::vector<Vec2>& path,
                                const std::vector<double>& times,
                                const std::vector<ClassObstacle>& obstacles,
                                const HomotopyOptions& options, double speed);

// teb_local_planner's equality: complex, both parts within `threshold`;
// space-time, the same sign for every obstacle whose value is at least
// `threshold` in both. Signatures of different kinds or sizes differ.
bool SameClass(const HomotopySignature& a, const HomotopySignature& b,
               double threshold);

}  // namespace tebvs

#endif  // TEBVS_HOMOTOPY_SIGNATURE_H_
