#include "sim/costmap.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

#include "sim/localization.h"

namespace tebvs {

RollingCostmap::RollingCostmap(const SimulationOptions& sim,
                               std::optional<OccupancyGrid> static_map,
                               bool unknown_is_occupied)
    : sim_(sim),
      map_(std::move(static_map)),
      unknown_is_occupied_(unknown_is_occupied),
      res_(sim.costmap_resolution),
      n_(std::max(1, static_cast<int>(std::lround(sim.costmap_size /
                                                  sim.costmap_resolution)))),
      marks_(static_cast<size_t>(n_) * n_, 0),
      static_(static_cast<size_t>(n_) * n_, 0) {}

bool RollingCostmap::CellOf(const Vec2& p, int* i, int* j) const {
  const int64_t gx = static_cast<int64_t>(std::floor(p.x / res_));
  const int64_t gy = static_cast<int64_t>(std::floor(p.y / res_));
  if (gx < ox_ || gy < oy_ || gx >= ox_ + n_ || gy >= oy_ + n_) return false;
  *i = static_cast<int>(gx - ox_);
  *j = static_cast<int>(gy - oy_);
  return true;
}

void RollingCostmap::UpdateOrigin(const Vec2& robot) {
  const int64_t nx = static_cast<int64_t>(std::floor(robot.x / res_)) - n_ / 2;
  const int64_t ny = static_cast<int64_t>(std::floor(robot.y / res_)) - n_ / 2;
  if (nx == ox_ && ny == oy_) return;
  std::vector<uint8_t> moved(marks_.size(), 0);
  for (int j = 0; j < n_; ++j) {
    const int64_t sj = ny + j - oy_;  // the same cell in the old window
    if (sj < 0 || sj >= n_) continue;
    for (int i = 0; i < n_; ++i) {
      const int64_t si = nx + i - ox_;
      if (si < 0 || si >= n_) continue;
      moved[Index(i, j)] =
          marks_[Index(static_cast<int>(si), static_cast<int>(sj))];
    }
  }
  marks_ = std::move(moved);
  ox_ = nx;
  oy_ = ny;
}

template <typename F>
void RollingCostmap::Raytrace(int64_t x0, int64_t y0, int64_t x1, int64_t y1,
                              F f) const {
  const int64_t dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
  const int64_t sx = x1 >= x0 ? 1 : -1, sy = y1 >= y0 ? 1 : -1;
  // costmap_2d's bresenham2D: steps along the major axis, the end excluded.
  const bool x_major = dx >= dy;
  const int64_t da = x_major ? dx : dy, db = x_major ? dy : dx;
  int64_t error = da / 2;
  int64_t x = x0, y = y0;
  for (int64_t k = 0; k < da; ++k) {
    const int64_t i = x - ox_, j = y - oy_;
    if (i >= 0 && j >= 0 && i < n_ && j < n_)
      f(static_cast<int>(i), static_cast<int>(j));
    if (x_major) {
      x += sx;
    } else {
      y += sy;
    }
    error += db;
    if (error >= da) {
      if (x_major) {
        y += sy;
      } else {
        x += sx;
      }
      error -= da;
    }
  }
}

void RollingCostmap::AddScan(const LaserScan& scan, const Pose2& laser) {
  const int64_t x0 = static_cast<int64_t>(std::floor(laser.x() / res_));
  const int64_t y0 = static_cast<int64_t>(std::floor(laser.y() / res_));
  const int n = static_cast<int>(scan.ranges.size());
  auto end_of = [&](int k, double r) {
    const double a = laser.theta() + scan.Angle(k);
    return Vec2{laser.x() + r * std::cos(a), laser.y() + r * std::sin(a)};
  };
  // No beam clears beyond the window: a longer ray (raytrace_range up to the
  // parameter limit, a beam without a return) is clipped to its diagonal, so
  // the walk stays within the window's cells.
  const double window = 2.0 * n_ * res_;
  for (int k = 0; k < n; ++k) {
    const double r = std::min({scan.ranges[k], sim_.raytrace_range, window});
    const Vec2 e = end_of(k, r);
    Raytrace(x0, y0, static_cast<int64_t>(std::floor(e.x / res_)),
             static_cast<int64_t>(std::floor(e.y / res_)),
             [&](int i, int j) { marks_[Index(i, j)] = 0; });
  }
  for (int k = 0; k < n; ++k) {
    const double r = scan.ranges[k];
    if (!(r < sim_.obstacle_range)) continue;
    int i, j;
    if (CellOf(end_of(k, r), &i, &j)) marks_[Index(i, j)] = kLethal;
  }
}

void RollingCostmap::UpdateStatic(const Pose2& map_from_costmap) {
  std::fill(static_.begin(), static_.end(), 0);
  if (!map_) return;
  for (int j = 0; j < n_; ++j) {
    for (int i = 0; i < n_; ++i) {
      const Vec2 p = Apply(map_from_costmap, CellCentre(i, j));
      int c, r;
      if (!map_->CellOf(p.x, p.y, &c, &r)) continue;
      const int8_t v = map_->At(c, r);
      if (v >= 65 || (v < 0 && unknown_is_occupied_))
        static_[Index(i, j)] = kLethal;
    }
  }
}

std::vector<Vec2> RollingCostmap::LethalCells() const {
  std::vector<Vec2> out;
  for (int j = 0; j < n_; ++j)
    for (int i = 0; i < n_; ++i)
      if (Lethal(i, j)) out.push_back(CellCentre(i, j));
  return out;
}

std::vector<uint8_t> RollingCostmap::Costs(double inscribed_radius,
                                           double cost_scaling_factor) const {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(marks_.size(), inf);
  // At most the window's size (the cast of a larger quotient is undefined).
  const int reach =
      static_cast<int>(std::min(std::ceil(sim_.costmap_inflation / res_ - 1e-9),
                                static_cast<double>(n_)));
  for (int j = 0; j < n_; ++j) {
    for (int i = 0; i < n_; ++i) {
      if (!Lethal(i, j)) continue;
      for (int b = std::max(0, j - reach); b <= std::min(n_ - 1, j + reach);
           ++b) {
        for (int a = std::max(0, i - reach); a <= std::min(n_ - 1, i + reach);
             ++a) {
          double& d = dist[Index(a, b)];
          d = std::min(d, std::hypot(a - i, b - j) * res_);
        }
      }
    }
  }
  std::vector<uint8_t> cost(marks_.size(), kFree);
  for (size_t k = 0; k < cost.size(); ++k) {
    const double d = dist[k];
    if (d == 0.0) {
      cost[k] = kLethal;
    } else if (d <= inscribed_radius) {
      cost[k] = kInscribed;
    } else if (d <= sim_.costmap_inflation + 1e-9) {  // cells exactly at it
      cost[k] = static_cast<uint8_t>(
          252.0 * std::exp(-cost_scaling_factor * (d - inscribed_radius)));
    }
  }
  return cost;
}

}  // namespace tebvs
