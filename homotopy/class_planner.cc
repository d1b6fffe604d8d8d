// Planning in distinctive topologies (see homotopy/class_planner.h).
#include "homotopy/class_planner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include "admm/admm.h"
#include "collision/scene.h"
#include "core/validate.h"
#include "homotopy/exploration.h"
#include "homotopy/selection.h"
#include "homotopy/signature.h"

namespace tebvs {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// One band: its planner, the class it was made for and the class it is in.
struct BandSlot {
  std::unique_ptr<Planner> planner;
  uint64_t id = 0;
  bool fresh = true;     // no band yet: initialize along `init_path`
  bool initial = false;  // made from the problem's initial path
  std::vector<Vec2> init_path;
  HomotopySignature origin;     // the path it was made from
  HomotopySignature signature;  // its band's, updated every plan
};

// The previous band from the pose nearest the new start (among its first
// ten), the new start first: teb_local_planner's updateAndPruneTEB.
void PrunedBand(const Band& band, const Pose2& start, std::vector<Vec2>* path,
                std::vector<double>* times) {
  path->clear();
  times->clear();
  const int n = band.num_poses();
  if (n == 0) return;
  int nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::min(n - 1, 10); ++i) {
    const double d =
        std::hypot(band.pose(i).x() - start.x(), band.pose(i).y() - start.y());
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  path->push_back(start.position());
  times->push_back(0.0);
  double t = 0.0;
  for (int i = nearest + 1; i < n; ++i) {
    t += band.dt(i - 1);
    path->push_back(band.pose(i).position());
    times->push_back(t);
  }
}

std::vector<Vec2> TrajectoryPath(const std::vector<TrajectoryPoint>& traj,
                                 std::vector<double>* times) {
  std::vector<Vec2> path;
  times->clear();
  for (const TrajectoryPoint& p : traj) {
    path.push_back({p.x, p.y});
    times->push_back(p.t - traj.front().t);
  }
  return path;
}

// PathSignature of paths among one plan's obstacles, the complex weights of
// the paths from the start to the goal computed once (a band's path and its
// trajectory run from the start to the goal: the weights depend only on the
// ends, so the signatures are PathSignature's bit for bit).
class PlanSignatures {
 public:
  PlanSignatures(const std::vector<ClassObstacle>& obstacles,
                 const HomotopyOptions& options, double speed,
                 const Vec2& start, const Vec2& goal)
      : obstacles_(obstacles),
        options_(options),
        speed_(speed),
        start_(start),
        goal_(goal),
        moving_(std::any_of(obstacles.begin(), obstacles.end(),
                            [](const ClassObstacle& o) { return o.dynamic; })) {
    if (!moving_ && !obstacles.empty())
      weights_ =
          ComplexWeights(start, goal, obstacles, options.h_signature_prescaler);
  }
  HomotopySignature operator()(const std::vector<Vec2>& path,
                               const std::vector<double>& times) const {
    const bool ends = path.size() >= 2 && path.front().x == start_.x &&
                      path.front().y == start_.y && path.back().x == goal_.x &&
                      path.back().y == goal_.y;
    if (moving_ || obstacles_.empty() || !ends)
      return PathSignature(path, times, obstacles_, options_, speed_);
    return ComplexSignature(path, obstacles_, weights_);
  }

 private:
  const std::vector<ClassObstacle>& obstacles_;
  const HomotopyOptions& options_;
  const double speed_;
  const Vec2 start_, goal_;
  const bool moving_;
  std::vector<std::complex<double>> weights_;
};

bool GoalMoved(const Band& band, const Problem& p) {
  if (band.num_poses() < 2) return false;
  const TrajectoryOptions& tr = p.config.trajectory;
  const Pose2& g = band.poses().back();
  return std::hypot(p.goal.pose.x() - g.x(), p.goal.pose.y() - g.y()) >=
             tr.force_reinit_new_goal_dist ||
         std::abs(NormalizeAngle(p.goal.pose.theta() - g.theta())) >=
             tr.force_reinit_new_goal_angular;
}

}  // namespace

struct ClassPlanner::Impl {
  std::function<Planner()> make_planner;
  std::unique_ptr<Planner> single;  // classes disabled
  std::vector<BandSlot> bands;
  uint64_t next_id = 1;
  uint64_t last_best = 0;  // 0: none
  SwitchState switching;
  uint64_t plans = 0;
  std::mt19937_64 drop_rng{0};
  // The exploration's scene, kept while the obstacles and map stay the same.
  std::shared_ptr<const CollisionScene> scene;
  bool scene_valid = false;
  std::vector<Obstacle> scene_obstacles;
  std::optional<MapSpec> scene_map;
  uint64_t scene_version = 0;
  bool scene_dynamic = true, scene_unknown_occupied = false;

  Status UpdateScene(const Problem& p) {
    const ObstacleOptions& oo = p.config.obstacles;
    const bool same =
        scene_valid && scene_dynamic == oo.include_dynamic_obstacles &&
        scene_unknown_occupied == oo.unknown_is_occupied &&
        (p.scene_version != 0
             ? p.scene_version == scene_version
             : p.obstacles == scene_obstacles && p.map == scene_map);
    if (same) return Status::Ok();
    StatusOr<std::shared_ptr<const CollisionScene>> s =
        CollisionScene::BuildIfAny(p);
    if (!s.ok()) return s.status();
    scene = std::move(s).value();
    scene_valid = true;
    scene_obstacles = p.obstacles;
    scene_map = p.map;
    scene_version = p.scene_version;
    scene_dynamic = oo.include_dynamic_obstacles;
    scene_unknown_occupied = oo.unknown_is_occupied;
    return Status::Ok();
  }

  BandSlot NewBand(bool initial, std::vector<Vec2> path,
                   HomotopySignature origin) {
    BandSlot b;
    b.planner = std::make_unique<Planner>(make_planner());
    b.id = next_id++;
    b.initial = initial;
    b.init_path = std::move(path);
    b.origin = std::move(origin);
    return b;
  }

  StatusOr<Result> Plan(const Problem& problem, double time);
};

namespace {

// The problem band `b` plans.
Problem BandProblem(const Problem& problem, const BandSlot& b,
                    bool initial_class) {
  Problem p = problem;
  if (b.fresh && !b.initial) {
    p.initial_path = b.init_path;  // already round the obstacles
    p.config.trajectory.detour_search = false;
  }
  if (!problem.config.homotopy.viapoints_all_candidates && !initial_class)
    p.via_points.clear();
  return p;
}

}  // namespace

StatusOr<Result> ClassPlanner::Impl::Plan(const Problem& problem, double time) {
  const Clock::time_point t0 = Clock::now();
  const HomotopyOptions& ho = problem.config.homotopy;
  if (!ho.enable_homotopy_class_planning) {
    bands.clear();
    last_best = 0;
    if (!single) single = std::make_unique<Planner>(make_planner());
    return single->Plan(problem);
  }
  single.reset();
  if (Status s = ValidateProblem(problem); !s.ok()) return s;
  if (Status s = UpdateScene(problem); !s.ok()) return s;
  ++plans;
  if (plans == 1)
    drop_rng.seed(static_cast<uint64_t>(ho.roadmap_graph_seed) + 17);
  const double speed = problem.config.robot.max_vel_x;
  const double threshold = ho.h_signature_threshold;
  const std::vector<ClassObstacle> obstacles =
      ClassObstacles(problem, scene.get());
  const PlanSignatures signature_of(obstacles, ho, speed,
                                    problem.start.pose.position(),
                                    problem.goal.pose.position());

  // Goal moved far: every band starts afresh (teb_local_planner clears them).
  if (!bands.empty() && GoalMoved(bands.front().planner->band(), problem)) {
    bands.clear();
    last_best = 0;
  }
  // The last chosen band first, then the rest in their order; the kept bands'
  // classes renewed, one band per class but in the last chosen band's class
  // (the best class) up to max_number_plans_in_current_class
  // (teb_local_planner's addEquivalenceClassIfNew).
  std::stable_partition(bands.begin(), bands.end(),
                        [&](const BandSlot& b) { return b.id == last_best; });
  const int per_best = std::max(1, ho.max_number_plans_in_current_class);
  std::optional<HomotopySignature> best_class;
  auto in_best_class = [&](const HomotopySignature& s) {
    return best_class && SameClass(*best_class, s, threshold);
  };
  auto count_in_best = [&](const std::vector<BandSlot>& list) {
    int n = 0;
    for (const BandSlot& b : list) n += in_best_class(b.signature) ? 1 : 0;
    return n;
  };
  {
    std::vector<BandSlot> kept;
    std::vector<Vec2> path;
    std::vector<double> times;
    for (BandSlot& b : bands) {
      // A planner that failed has dropped its band: it starts afresh.
      if (!b.fresh && b.planner->band().num_poses() < 2) b.fresh = true;
      if (!b.fresh) {
        PrunedBand(b.planner->band(), problem.start.pose, &path, &times);
        path.back() = problem.goal.pose.position();
        b.signature = signature_of(path, times);
      } else {
        b.signature = b.origin;
      }
      if (!b.signature.Valid()) continue;
      if (kept.empty() && b.id == last_best) best_class = b.signature;
      bool duplicate = false;
      for (const BandSlot& k : kept)
        duplicate = duplicate || SameClass(k.signature, b.signature, threshold);
      if (duplicate &&
          !(in_best_class(b.signature) && count_in_best(kept) < per_best))
        continue;
      kept.push_back(std::move(b));
    }
    bands = std::move(kept);
    while (static_cast<int>(bands.size()) > ho.max_number_classes)
      bands.pop_back();
  }
  // The initial path (or the straight line) as a band if its class is new.
  std::vector<Vec2> initial_path;
  if (problem.initial_path.size() >= 2) {
    initial_path = problem.initial_path;
    initial_path.front() = problem.start.pose.position();
    initial_path.back() = problem.goal.pose.position();
  } else {
    initial_path = {problem.start.pose.position(),
                    problem.goal.pose.position()};
  }
  const HomotopySignature initial_sig = signature_of(initial_path, {});
  auto known_class = [&](const HomotopySignature& s) {
    for (const BandSlot& b : bands)
      if (SameClass(b.signature, s, threshold) ||
          SameClass(b.origin, s, threshold))
        return true;
    return false;
  };
  // (In the best class while it has room for another band: a second start
  // there, as teb_local_planner adds the initial plan every plan.)
  if (static_cast<int>(bands.size()) < ho.max_number_classes &&
      (!known_class(initial_sig) ||
       (in_best_class(initial_sig) && count_in_best(bands) < per_best)))
    bands.push_back(NewBand(true, {}, initial_sig));
  // Exploration of new classes.
  if (static_cast<int>(bands.size()) < ho.max_number_classes) {
    ExplorationInput in;
    in.start = problem.start.pose;
    in.goal = problem.goal.pose;
    in.obstacles = &obstacles;
    in.scene = scene.get();
    in.min_obstacle_dist = problem.config.obstacles.min_obstacle_dist;
    in.speed = speed;
    in.options = &ho;
    in.seed = static_cast<uint64_t>(ho.roadmap_graph_seed) * 1000003ULL + plans;
    for (const BandSlot& b : bands) {
      in.known.push_back(b.signature);
      in.known.push_back(b.origin);
    }
    in.wanted = ho.max_number_classes - static_cast<int>(bands.size());
    if (best_class) {
      in.extra_class = *best_class;
      in.extra_wanted = std::max(0, per_best - count_in_best(bands));
    }
    const ExplorationGraph graph = BuildExplorationGraph(in);
    for (CandidatePath& c : SearchClasses(graph, in)) {
      HomotopySignature sig = c.signature;
      bands.push_back(NewBand(false, std::move(c.points), std::move(sig)));
    }
  }
  // Bands dropped at random (selection_dropping_probability), never the
  // last chosen, and never all: without the last chosen among them the first
  // stays.
  if (ho.selection_dropping_probability > 0 && bands.size() > 1) {
    std::bernoulli_distribution drop(ho.selection_dropping_probability);
    bool has_last = false;
    for (const BandSlot& b : bands) has_last = has_last || b.id == last_best;
    std::vector<BandSlot> kept;
    for (size_t i = 0; i < bands.size(); ++i) {
      const bool keep = bands[i].id == last_best || (!has_last && i == 0);
      if (keep || !drop(drop_rng)) kept.push_back(std::move(bands[i]));
    }
    bands = std::move(kept);
  }

  // Optimize every band, the first on this thread, under the budget.
  const int k = static_cast<int>(bands.size());
  std::vector<Problem> problems;
  std::vector<bool> initial_class(k);
  for (int i = 0; i < k; ++i) {
    initial_class[i] = SameClass(bands[i].signature, initial_sig, threshold);
    problems.push_back(BandProblem(problem, bands[i], initial_class[i]));
  }
  const double budget = problem.config.optimization.max_solve_time;
  std::vector<std::optional<StatusOr<Result>>> results(k);
  // The signature of each band's new trajectory, computed by its thread.
  std::vector<std::optional<HomotopySignature>> new_signatures(k);
  std::vector<bool> warm(k);
  for (int i = 0; i < k; ++i) {
    warm[i] = !bands[i].fresh;
    // One scene for every band (not one built per band).
    if (bands[i].planner->scene() != scene)
      bands[i].planner->ShareScene(problems[i], scene);
  }
  std::atomic<int> next{0};
  auto work = [&]() {
    for (int i = next++; i < k; i = next++) {
      if (budget > 0) {
        const double left = budget - Seconds(t0, Clock::now());
        if (left <= 0 && i > 0) continue;  // skipped: budget spent
        problems[i].config.optimization.max_solve_time =
            std::max(left, 0.1 * budget);
      }
      results[i] = bands[i].planner->Plan(problems[i]);
      if (results[i]->ok()) {
        std::vector<double> times;
        const std::vector<Vec2> path =
            TrajectoryPath((*results[i])->trajectory, &times);
        if (path.size() >= 2) new_signatures[i] = signature_of(path, times);
      }
    }
  };
  int threads = 1;
  if (ho.enable_multithreading)
    threads = ho.homotopy_threads > 0 ? std::min(ho.homotopy_threads, k) : k;
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
  }
  for (int i = 0; i < k; ++i)
    if (results[i] && !results[i]->ok()) return results[i]->status();

  // Classes of the new bands, duplicates and detours dropped, the choice.
  std::vector<CandidateBand> cands(k);
  std::vector<std::string> dropped(k);
  std::vector<SelectionEntry> entries(k);
  for (int i = 0; i < k; ++i) {
    CandidateBand& c = cands[i];
    c.warm = warm[i];
    c.initial_plan_class = initial_class[i];
    if (!results[i]) {
      c.planned = false;
      c.cost = std::numeric_limits<double>::infinity();
      dropped[i] = "max_solve_time";
      entries[i].selectable = false;
      continue;
    }
    const Result& r = **results[i];
    bands[i].fresh = false;
    if (new_signatures[i]) bands[i].signature = std::move(*new_signatures[i]);
    c.space_time = bands[i].signature.space_time;
    c.signature = bands[i].signature.AsVector();
    c.status = r.status;
    c.feasible = r.status != PlanStatus::kFailed && r.feasible;
    c.cost = SelectionCost(r, ho);
    c.duration = r.duration;
    c.trajectory = r.trajectory;
    c.initial_plan_class =
        SameClass(bands[i].signature, initial_sig, threshold);
    // One band per class, up to max_number_plans_in_current_class in the
    // last chosen band's.
    int same = 0;
    for (int j = 0; j < i; ++j)
      if (results[j] && dropped[j].empty() &&
          SameClass(bands[j].signature, bands[i].signature, threshold))
        ++same;
    if (same > 0) {
      bool best = false;
      for (int j = 0; j <= i && !best; ++j)
        best = results[j] && bands[j].id == last_best &&
               SameClass(bands[j].signature, bands[i].signature, threshold);
      if (same >= (best ? per_best : 1)) dropped[i] = "duplicate class";
    }
    entries[i].cost = c.cost;
    entries[i].selectable = dropped[i].empty();
    entries[i].last_best = bands[i].id == last_best;
    entries[i].initial_class = c.initial_plan_class;
  }
  if (ho.delete_detours_backwards) {
    // Relative to the last chosen band if it is still good, else the least
    // cost.
    int ref = -1;
    for (int i = 0; i < k; ++i)
      if (entries[i].selectable && std::isfinite(entries[i].cost) &&
          (ref < 0 || entries[i].last_best ||
           (!entries[ref].last_best && entries[i].cost < entries[ref].cost)))
        ref = i;
    for (int i = 0; ref >= 0 && i < k; ++i) {
      if (i == ref || !entries[i].selectable) continue;
      const std::string why =
          DetourReason(cands[i].trajectory, cands[i].duration,
                       cands[ref].trajectory, cands[ref].duration, ho);
      if (!why.empty()) {
        dropped[i] = why;
        entries[i].selectable = false;
      }
    }
  }
  int chosen = SelectBand(entries, ho, time, &switching);
  if (chosen < 0) {
    // Nothing feasible: the last chosen band's plan if it ran, else the
    // first band's (always planned); its status says what is wrong.
    chosen = 0;
    for (int i = 0; i < k; ++i)
      if (results[i] && bands[i].id == last_best) chosen = i;
  }
  for (int i = 0; i < k; ++i) cands[i].dropped = dropped[i];
  cands[chosen].chosen = true;
  Result out = std::move(**results[chosen]);
  last_best = bands[chosen].id;
  // Bands kept for the next plan: planned, in a class of their own, feasible
  // (teb_local_planner drops the others), and the chosen one.
  std::vector<BandSlot> kept;
  for (int i = 0; i < k; ++i) {
    const bool keep = i == chosen || (!results[i] && !bands[i].fresh) ||
                      (results[i] && dropped[i].empty() && cands[i].feasible);
    if (keep) kept.push_back(std::move(bands[i]));
  }
  bands = std::move(kept);
  out.candidates = std::move(cands);
  out.stats.solve_time_ms = 1e3 * Seconds(t0, Clock::now());
  return out;
}

ClassPlanner::ClassPlanner() : ClassPlanner([] { return MakePlanner(); }) {}
ClassPlanner::ClassPlanner(std::function<Planner()> make_planner)
    : impl_(std::make_unique<Impl>()) {
  impl_->make_planner = std::move(make_planner);
}
ClassPlanner::~ClassPlanner() = default;
ClassPlanner::ClassPlanner(ClassPlanner&&) noexcept = default;
ClassPlanner& ClassPlanner::operator=(ClassPlanner&&) noexcept = default;

StatusOr<Result> ClassPlanner::Plan(const Problem& problem, double time) {
  return impl_->Plan(problem, time);
}

StatusOr<std::shared_ptr<const CollisionScene>> ClassPlanner::SceneFor(
    const Problem& problem) {
  Impl& im = *impl_;
  // One band: the planner's own scene, which its next Plan() reuses.
  if (!problem.config.homotopy.enable_homotopy_class_planning) {
    if (!im.single) im.single = std::make_unique<Planner>(im.make_planner());
    return im.single->SceneFor(problem);
  }
  if (Status s = im.UpdateScene(problem); !s.ok()) return s;
  return im.scene;
}

void ClassPlanner::Reset() {
  // The bands and the selection state go; the single planner (its band
  // reset) and the scenes stay: a map is not rebuilt after every failure.
  auto fresh = std::make_unique<Impl>();
  Impl& old = *impl_;
  fresh->make_planner = std::move(old.make_planner);
  fresh->single = std::move(old.single);
  if (fresh->single) fresh->single->Reset();
  fresh->scene = std::move(old.scene);
  fresh->scene_valid = old.scene_valid;
  fresh->scene_obstacles = std::move(old.scene_obstacles);
  fresh->scene_map = std::move(old.scene_map);
  fresh->scene_version = old.scene_version;
  fresh->scene_dynamic = old.scene_dynamic;
  fresh->scene_unknown_occupied = old.scene_unknown_occupied;
  impl_ = std::move(fresh);
}

int ClassPlanner::num_bands() const {
  return impl_->single ? 1 : static_cast<int>(impl_->bands.size());
}

}  // namespace tebvs
