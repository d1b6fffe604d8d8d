#include "sim/tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tebvs {
namespace {

struct Blob {
  Vec2 centroid;
  double radius = 0.0;
};

// Least-squares slope of the centroids over time.
Vec2 Slope(const std::deque<std::pair<double, Vec2>>& h) {
  double mt = 0, mx = 0, my = 0;
  for (const auto& [t, p] : h)
    mt += t / h.size(), mx += p.x / h.size(), my += p.y / h.size();
  double stt = 0, stx = 0, sty = 0;
  for (const auto& [t, p] : h) {
    stt += (t - mt) * (t - mt);
    stx += (t - mt) * (p.x - mx);
    sty += (t - mt) * (p.y - my);
  }
  if (stt <= 0) return Vec2{0.0, 0.0};
  return Vec2{stx / stt, sty / stt};
}

}  // namespace

void ObstacleTracker::Update(const LaserScan& scan, const Pose2& laser,
                             double t) {
  // Segments of consecutive returns.
  std::vector<std::vector<Vec2>> segments;
  bool open = false;  // the last segment is still growing
  bool first_at_beam0 = false, last_at_end = false;
  const size_t n = scan.ranges.size();
  for (size_t k = 0; k < n; ++k) {
    const double r = scan.ranges[k];
    if (!(r < sim_.obstacle_range)) {
      open = false;
      continue;
    }
    const double a = laser.theta() + scan.Angle(static_cast<int>(k));
    const Vec2 p{laser.x() + r * std::cos(a), laser.y() + r * std::sin(a)};
    if (!open || std::hypot(p.x - segments.back().back().x,
                            p.y - segments.back().back().y) > sim_.tracker_gap)
      segments.emplace_back();
    if (k == 0) first_at_beam0 = true;
    segments.back().push_back(p);
    open = true;
    last_at_end = k + 1 == n;
  }
  // A full circle's last beam is next to its first (the +-180 degree seam):
  // a segment across it is one segment, the last beams' then the first's.
  const bool full_circle =
      n > 1 && std::abs(scan.angle_increment) * n >= 2.0 * kPi - 1e-9;
  if (full_circle && first_at_beam0 && last_at_end && segments.size() > 1 &&
      std::hypot(segments.back().back().x - segments.front().front().x,
                 segments.back().back().y - segments.front().front().y) <=
          sim_.tracker_gap) {
    segments.back().insert(segments.back().end(), segments.front().begin(),
                           segments.front().end());
    segments.erase(segments.begin());
  }
  std::vector<Blob> blobs;
  for (const std::vector<Vec2>& seg : segments) {
    Blob b;
    for (const Vec2& p : seg) {
      b.centroid.x += p.x / seg.size();
      b.centroid.y += p.y / seg.size();
    }
    const double extent =
        std::hypot(seg.back().x - seg.front().x, seg.back().y - seg.front().y);
    b.radius = std::max(0.5 * extent, sim_.costmap_resolution);
    blobs.push_back(b);
  }
  // Nearest-neighbour association, each track and blob used once.
  std::vector<bool> used(tracks_.size(), false);
  for (const Blob& b : blobs) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < tracks_.size(); ++i) {
      if (used[i]) continue;
      const Track& tr = tracks_[i];
      const double dt = t - tr.last_seen;
      const Vec2 pred{tr.position.x + tr.velocity.x * dt,
                      tr.position.y + tr.velocity.y * dt};
      const double d = std::hypot(b.centroid.x - pred.x, b.centroid.y - pred.y);
      if (d < best_d && d <= sim_.tracker_gate)
        best = static_cast<int>(i), best_d = d;
    }
    if (best < 0) {
      Track tr;
      tr.id = next_id_++;
      tr.position = b.centroid;
      tr.radius = b.radius;
      tr.first_seen = tr.last_seen = t;
      tr.history.push_back({t, b.centroid});
      tracks_.push_back(tr);
      used.push_back(true);
      continue;
    }
    used[best] = true;
    Track& tr = tracks_[best];
    tr.history.push_back({t, b.centroid});
    while (!tr.history.empty() &&
           tr.history.front().first < t - sim_.tracker_window - 1e-9)
      tr.history.pop_front();
    tr.velocity = Slope(tr.history);
    tr.position = b.centroid;
    tr.radius = std::max(tr.radius, b.radius);
    tr.last_seen = t;
    tr.moving =
        t - tr.first_seen >= sim_.tracker_window - 1e-9 &&
        std::hypot(tr.velocity.x, tr.velocity.y) > sim_.tracker_min_speed;
  }
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& tr) {
                                 return t - tr.last_seen > sim_.tracker_window;
                               }),
                tracks_.end());
}

}  // namespace tebvs
