// Moving obstacles tracked from successive laser scans (docs/simulation.md,
// "Perception"), as costmap_converter's dynamic-obstacle tracking does in
// spirit: each scan's returns are split into segments where consecutive
// returns are more than tracker_gap apart, each segment's centroid is
// associated with the nearest track predicted to the scan's time (within
// tracker_gate + speed * dt), and a track's velocity is the least-squares
// slope of its centroids over the last tracker_window seconds. A track is
// moving once it has been seen for tracker_window and its speed exceeds
// tracker_min_speed; it is dropped when not seen for tracker_window.
// Everything in the costmap's frame.
#ifndef TEBVS_SIM_TRACKER_H_
#define TEBVS_SIM_TRACKER_H_

#include <deque>
#include <vector>

#include "tebvs/core/options.h"
#include "tebvs/core/se2.h"
#include "tebvs/sim/laser.h"

namespace tebvs {

struct Track {
  int id = 0;
  Vec2 position;        // the last centroid, moved to the last update's time
  Vec2 velocity;        // [m/s]
  double radius = 0.0;  // half the segment's extent, at least a cell
  double first_seen = 0.0, last_seen = 0.0;
  bool moving = false;
  std::deque<std::pair<double, Vec2>> history;  // (time, centroid)
};

class ObstacleTracker {
 public:
  explicit ObstacleTracker(const SimulationOptions& sim) : sim_(sim) {}
  // A scan taken at time t by a laser at `laser` (costmap frame).
  void Update(const LaserScan& scan, const Pose2& laser, double t);
  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  SimulationOptions sim_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
};

}  // namespace tebvs

#endif  // TEBVS_SIM_TRACKER_H_
