// Obstacle association and band clearance.
#include "collision/association.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tebvs {

namespace {

// AssociatePose into `out`, with the caller's buffers (reused along a band).
void AssociateInto(const CollisionScene& scene, const Footprint& fp,
                   const Pose2& p, double t, const ObstacleOptions& o,
                   std::vector<int>* candidates_buffer, ConvexShape* scratch,
                   std::vector<int>* out_buffer) {
  std::vector<int>& candidates = *candidates_buffer;
  std::vector<int>& out = *out_buffer;
  const double force =
      o.obstacle_association_force_inclusion_factor * o.min_obstacle_dist;
  const double cutoff =
      o.obstacle_association_cutoff_factor * o.min_obstacle_dist;
  const double radius = std::max({cutoff, force, o.inflation_dist,
                                  o.dynamic_obstacle_inflation_dist}) +
                        fp.bounding_radius;
  scene.Query(p.x(), p.y(), radius, t, &candidates);
  int left = -1, right = -1;
  double left_d = std::numeric_limits<double>::infinity(), right_d = left_d;
  for (int k : candidates) {
    const ConvexShape& shape = scene.ShapeAt(k, t, scratch);
    const double d = fp.SignedDistanceTo(p.data(), shape);
    if (d < force) {
      out.push_back(k);
      continue;
    }
    if (d > cutoff) continue;
    double cx = 0, cy = 0;
    for (const Vec2& v : shape.vertices) {
      cx += v.x / shape.vertices.size();
      cy += v.y / shape.vertices.size();
    }
    const double side =
        std::cos(p.theta()) * (cy - p.y()) - std::sin(p.theta()) * (cx - p.x());
    if (side > 0) {
      if (d < left_d) left_d = d, left = k;
    } else if (d < right_d) {
      right_d = d, right = k;
    }
  }
  if (left >= 0) out.push_back(left);
  if (right >= 0) out.push_back(right);
  std::sort(out.begin(), out.end());
}

// teb_local_planner's legacy association (AddEdgesObstaclesLegacy) of the
// static obstacles: each acts on the pose nearest to it (the middle pose when
// obstacle_poses_affected >= n) and the floor(obstacle_poses_affected / 2) - 1
// poses on either side, not on start and goal; none if the nearest pose is the
// first two or the last. Replaces the static entries of `out` (the moving
// obstacles keep the default association).
void AssociateLegacy(const CollisionScene& scene, const Band& band,
                     const ObstacleOptions& o,
                     std::vector<std::vector<int>>* out) {
  const int n = band.num_poses();
  for (std::vector<int>& at : *out) {
    at.erase(std::remove_if(at.begin(), at.end(),
                            [&](int k) { return !scene.obstacle(k).dynamic; }),
             at.end());
  }
  const Footprint point = Footprint::From(FootprintSpec{});
  for (int k = 0; k < scene.size(); ++k) {
    if (scene.obstacle(k).dynamic) continue;
    const ConvexShape shape = scene.ShapeAt(k, 0.0);
    int index = n / 2;
    if (o.obstacle_poses_affected < n) {
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i) {
        const double d = point.SignedDistanceTo(band.pose(i).data(), shape);
        if (d < best) best = d, index = i;
      }
    }
    if (index <= 1 || index > n - 2) continue;
    const int reach = o.obstacle_poses_affected / 2;
    for (int i = std::max(1, index - reach + 1);
         i <= std::min(n - 2, index + reach - 1); ++i) {
      (*out)[i].push_back(k);
    }
    if (reach == 0) (*out)[index].push_back(k);
  }
  for (std::vector<int>& at : *out) std::sort(at.begin(), at.end());
}

}  // namespace

std::vector<int> AssociatePose(const CollisionScene& scene, const Footprint& fp,
                               const Pose2& p, double t,
                               const ObstacleOptions& o) {
  std::vector<int> out, candidates;
  ConvexShape scratch;  // a moving obstacle's predicted shape
  if (!scene.empty())
    AssociateInto(scene, fp, p, t, o, &candidates, &scratch, &out);
  return out;
}

std::vector<std::vector<int>> AssociateObstacles(const CollisionScene& scene,
                                                 const Footprint& fp,
                                                 const Band& band,
                                                 const ObstacleOptions& o) {
  const int n = band.num_poses();
  std::vector<std::vector<int>> out(n);
  if (scene.empty() || n < 3) return out;
  const std::vector<double> t = band.TimeStamps();
  std::vector<int> candidates;
  ConvexShape scratch;  // a moving obstacle's predicted shape
  for (int i = 1; i + 1 < n; ++i) {
    AssociateInto(scene, fp, band.pose(i), t[i], o, &candidates, &scratch,
                  &out[i]);
  }
  if (o.legacy_obstacle_association) AssociateLegacy(scene, band, o, &out);
  return out;
}

BandClearance CheckBand(const CollisionScene& scene, const Footprint& fp,
                        const Band& band, int check_poses, double step,
                        double angle_step, double max_seconds) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  BandClearance out;
  if (scene.empty() || band.empty()) return out;
  int visits = 0;
  bool timed_out = false;
  auto out_of_time = [&] {
    // The clock every 64 queries: reading it costs about as much as one.
    if (max_seconds <= 0 || (++visits & 63) != 0) return false;
    return std::chrono::duration<double>(Clock::now() - t0).count() >=
           max_seconds;
  };
  const std::vector<double> t = band.TimeStamps();
  auto visit = [&](const Pose2& pose, double time, bool checked, bool is_pose) {
    const double d = scene.Clearance(fp, pose, time).distance;
    out.min_clearance = std::min(out.min_clearance, d);
    if (is_pose)
      out.min_clearance_at_poses = std::min(out.min_clearance_at_poses, d);
    if (d < 0) {
      out.collides = true;
      if (checked) out.first_poses_collide = true;
    }
  };
  for (int i = 0; i < band.num_poses(); ++i) {
    const bool checked = i < check_poses;
    visit(band.pose(i), t[i], checked, true);
    if (i + 1 == band.num_poses()) break;
    const Pose2& a = band.pose(i);
    const Pose2& b = band.pose(i + 1);
    const double dist = std::hypot(b.x() - a.x(), b.y() - a.y());
    const double turn = NormalizeAngle(b.theta() - a.theta());
    // teb_local_planner's feasibility region (the first check_poses poses) is
    // sampled whole; beyond it at most kMaxSegmentSamples per segment and
    // within max_seconds, and what was skipped is reported (`complete`).
    const bool region = i + 1 < check_poses;
    const double wanted =
        std::ceil(std::max(dist / step, std::abs(turn) / angle_step));
    const double cap = region ? kMaxRegionSegmentSamples : kMaxSegmentSamples;
    if (wanted > cap) (region ? out.region_complete : out.complete) = false;
    const int samples = static_cast<int>(std::min(wanted, cap));
    for (int k = 1; k < samples && (region || !timed_out); ++k) {
      if (!region && out_of_time()) {
        out.complete = false;
        timed_out = true;
        break;
      }
      const double f = static_cast<double>(k) / samples;
      visit(Pose2(a.x() + f * (b.x() - a.x()), a.y() + f * (b.y() - a.y()),
                  a.theta() + f * turn),
            t[i] + f * band.dt(i), checked && i + 1 < check_poses, false);
    }
  }
  return out;
}

}  // namespace tebvs
