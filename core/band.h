// The timed elastic band: poses s_0..s_n and intervals dT_0..dT_{n-1} (dT_i
// between s_i and s_{i+1}). Initialization, resizing, warm start and derived
// time stamps, after teb_local_planner's TimedElasticBand.
#ifndef TEBVS_CORE_BAND_H_
#define TEBVS_CORE_BAND_H_

#include <vector>

#include "tebvs/core/options.h"
#include "tebvs/core/se2.h"

namespace tebvs {

// What initialization needs to know of the robot and the trajectory options.
struct BandInitOptions {
  double max_vel_x = 0.4;
  double max_vel_theta = 0.3;
  double dt_ref = 0.3;
  double dt_min = 0.01;
  int min_samples = 3;
  // A first band has at most this many poses (at least start, goal and one
  // pose per rotation in place): a finer spacing than dt_ref gives.
  int max_samples = 500;
  bool allow_backwards = false;
  // Diff-drive: insert rotation in place at the start (and before the goal)
  // when the heading differs from the direction of travel. Car-like robots
  // cannot; omni robots need not (they turn while they drive: headings are
  // interpolated).
  bool rotate_in_place = true;
  bool interpolate_heading = false;  // omni
  static BandInitOptions From(const PlannerConfig& config);
};

class Band {
 public:
  Band() = default;

  int num_poses() const { return static_cast<int>(poses_.size()); }
  int num_intervals() const { return static_cast<int>(dts_.size()); }
  bool empty() const { return poses_.empty(); }
  const std::vector<Pose2>& poses() const { return poses_; }
  std::vector<Pose2>& poses() { return poses_; }
  const std::vector<double>& dts() const { return dts_; }
  std::vector<double>& dts() { return dts_; }
  const Pose2& pose(int i) const { return poses_[i]; }
  double dt(int i) const { return dts_[i]; }

  // Straight line from start to goal: rotation in place towards the goal
  // (diff-drive), poses spaced max_vel_x * dt_ref along the line with the
  // line's heading, rotation in place to the goal heading. Each dt is max(|d| /
  // max_vel_x, |dtheta| / max_vel_theta, dt_min). When that gives more than
  // max_samples poses, the spacing grows until it does not.
  void InitStraight(const Pose2& start, const Pose2& goal,
                    const BandInitOptions& options);

  // Along a path (e.g. a global plan): the path's first and last points stand
  // for the start and the goal; the points between become poses headed along
  // the path (every k-th of them when there are more than max_samples).
  void InitAlongPath(const Pose2& start, const std::vector<Vec2>& path,
                     const Pose2& goal, const BandInitOptions& options);

  // teb_local_planner's autoResize: split an interval > dt_ref + dt_hysteresis
  // (inserting the mean pose), merge one < dt_ref - dt_hysteresis, within
  // [min_samples, max_samples] poses, repeated until nothing changes (at most
  // 100 sweeps). Returns whether the band changed.
  bool AutoResize(double dt_ref, double dt_hysteresis, int min_samples,
                  int max_samples);
  // Whether AutoResize with these arguments would change the band.
  bool NeedsResize(double dt_ref, double dt_hysteresis, int min_samples,
                   int max_samples) const;

  // Warm start: drop the poses the robot has passed (the nearest of the first
  // 10, keeping min_samples) and move the start pose. Nearest by hypot(|dp|,
  // heading_scale * |dtheta|): teb_local_planner uses the position alone, which
  // cannot see progress while the robot rotates in place (all those poses share
  // one position); heading_scale = max_vel_x / max_vel_theta [m/rad] weighs a
  // turn by the distance driven in the same time.
  void UpdateStart(const Pose2& new_start, int min_samples,
                   double heading_scale = 0.0);
  void SetGoal(const Pose2& goal);

  // t_0 = 0, t_i = sum_{k<i} dT_k.
  std::vector<double> TimeStamps() const;
  double Duration() const;

  // Mean of two poses: midpoint, heading halfway along the shorter turn.
  static Pose2 Average(const Pose2& a, const Pose2& b);

 private:
  void AddPose(const Pose2& pose, const BandInitOptions& options);
  void AppendRotation(double target_theta, const BandInitOptions& options);
  void EnsureMinSamples(int min_samples);

  std::vector<Pose2> poses_;
  std::vector<double> dts_;
};

// Time to move from a to b at the velocity limits: max(|d| / v_max, |dtheta| /
// w_max, dt_min).
double EstimateDeltaT(const Pose2& a, const Pose2& b, double max_vel_x,
                      double max_vel_theta, double dt_min);

}  // namespace tebvs

#endif  // TEBVS_CORE_BAND_H_
