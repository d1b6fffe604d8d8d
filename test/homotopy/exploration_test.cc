// Candidate exploration: the number of classes found on small hand-made
// scenes against a hand count.
#include "homotopy/exploration.h"

#include <gtest/gtest.h>

#include "collision/scene.h"

namespace tebvs {
namespace {

struct Scene {
  Problem problem;
  std::shared_ptr<const CollisionScene> scene;
  std::vector<ClassObstacle> obstacles;
  HomotopyOptions options;

  explicit Scene(std::vector<Vec2> points) {
    problem.start.pose = Pose2(0, 0, 0);
    problem.goal.pose = Pose2(9, 0, 0);
    for (const Vec2& p : points) {
      Obstacle o;
      o.position = p;
      problem.obstacles.push_back(o);
    }
    scene = CollisionScene::BuildIfAny(problem).value();
    obstacles = ClassObstacles(problem, scene.get());
    options.max_number_classes = 20;
  }

  // The exploration's input for this scene (min_obstacle_dist 0.3).
  ExplorationInput Input() const {
    ExplorationInput in;
    in.start = problem.start.pose;
    in.goal = problem.goal.pose;
    in.obstacles = &obstacles;
    in.scene = scene.get();
    in.min_obstacle_dist = 0.3;
    in.options = &options;
    return in;
  }

  int Count(bool simple, int samples = 15, uint64_t seed = 1) {
    options.simple_exploration = simple;
    options.roadmap_graph_no_samples = samples;
    ExplorationInput in = Input();
    in.seed = seed;
    const ExplorationGraph g = BuildExplorationGraph(in);
    return static_cast<int>(SearchClasses(g, in).size());
  }
};

TEST(Exploration, NoObstacleIsOneClass) {
  Scene s({});
  EXPECT_EQ(s.Count(true), 1);
  EXPECT_EQ(s.Count(false), 1);
}

TEST(Exploration, OneObstacleAheadIsTwoClasses) {
  Scene s({{4.5, 0.0}});
  EXPECT_EQ(s.Count(true), 2);          // left, right
  EXPECT_EQ(s.Count(false, 40, 3), 2);  // the roadmap finds both too
}

TEST(Exploration, TwoObstaclesInARowAreFourClasses) {
  // Left or right of each: LL, LR, RL, RR.
  Scene s({{3.0, 0.0}, {6.0, 0.0}});
  EXPECT_EQ(s.Count(true), 4);
}

TEST(Exploration, TwoObstaclesSideBySideAreThreeClasses) {
  // Both left, between, both right (a path cannot pass right of the upper
  // and left of the lower one without going backwards).
  Scene s({{4.5, 1.5}, {4.5, -1.5}});
  EXPECT_EQ(s.Count(true), 3);
}

TEST(Exploration, ObstacleBehindTheStartIsNotExplored) {
  Scene s({{-2.0, 0.0}});
  EXPECT_EQ(s.Count(true), 1);
}

TEST(Exploration, StopsAtMaxNumberClassesMinusKnown) {
  Scene s({{3.0, 0.0}, {6.0, 0.0}});
  s.options.max_number_classes = 3;
  EXPECT_EQ(s.Count(true), 3);
  s.options.max_number_classes = 20;
  // A known class is not found again.
  s.options.simple_exploration = true;
  ExplorationInput in = s.Input();
  const ExplorationGraph g = BuildExplorationGraph(in);
  const std::vector<CandidatePath> all = SearchClasses(g, in);
  ASSERT_EQ(all.size(), 4u);
  in.known = {all[1].signature};
  in.wanted = 10;
  const std::vector<CandidatePath> rest = SearchClasses(g, in);
  ASSERT_EQ(rest.size(), 3u);
  for (const CandidatePath& c : rest)
    EXPECT_FALSE(SameClass(c.signature, all[1].signature, 0.1));
}

// max_number_plans_in_current_class: a known class may be found once more
// when it is the extra class, and that path counts towards `wanted`.
TEST(Exploration, ExtraPathInTheCurrentClass) {
  Scene s({{3.0, 0.0}, {6.0, 0.0}});
  s.options.simple_exploration = true;
  ExplorationInput in = s.Input();
  const ExplorationGraph g = BuildExplorationGraph(in);
  const std::vector<CandidatePath> all = SearchClasses(g, in);
  ASSERT_EQ(all.size(), 4u);
  in.known = {all[2].signature};
  in.extra_class = all[2].signature;
  in.extra_wanted = 1;
  in.wanted = 10;
  const std::vector<CandidatePath> found = SearchClasses(g, in);
  ASSERT_EQ(found.size(), 4u);  // the 3 other classes and one in all[2]'s
  int in_extra = 0;
  for (const CandidatePath& c : found)
    in_extra += SameClass(c.signature, all[2].signature, 0.1) ? 1 : 0;
  EXPECT_EQ(in_extra, 1);
  in.wanted = 2;  // the extra path counts
  EXPECT_EQ(SearchClasses(g, in).size(), 2u);
}

TEST(Exploration, RoadmapIsSeeded) {
  Scene s({{3.0, 0.5}, {6.0, -0.5}});
  ExplorationInput in;
  in.start = s.problem.start.pose;
  in.goal = s.problem.goal.pose;
  in.obstacles = &s.obstacles;
  in.scene = s.scene.get();
  in.options = &s.options;
  in.seed = 7;
  const ExplorationGraph a = BuildExplorationGraph(in);
  const ExplorationGraph b = BuildExplorationGraph(in);
  ASSERT_EQ(a.vertices.size(), 17u);  // start, 15 samples, goal
  for (size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_EQ(a.vertices[i].x, b.vertices[i].x);
    EXPECT_EQ(a.vertices[i].y, b.vertices[i].y);
    // Inside the rectangle of width 6 round the start-goal line.
    EXPECT_LE(std::abs(a.vertices[i].y), 3.0);
    EXPECT_GE(a.vertices[i].x, 0.0);
    EXPECT_LE(a.vertices[i].x, 9.0);
  }
  in.seed = 8;
  const ExplorationGraph c = BuildExplorationGraph(in);
  EXPECT_NE(a.vertices[1].x, c.vertices[1].x);
}

TEST(Exploration, EdgesKeepClearOfObstaclesAndGoForward) {
  Scene s({{4.5, 0.0}});
  s.options.simple_exploration = true;
  ExplorationInput in = s.Input();
  const ExplorationGraph g = BuildExplorationGraph(in);
  ASSERT_EQ(g.vertices.size(), 4u);  // start, two keypoints, goal
  // No straight edge start -> goal through the obstacle.
  for (int j : g.edges[0]) EXPECT_NE(j, 3);
  // Keypoints 0.3 + 0.1 beside it.
  EXPECT_NEAR(std::abs(g.vertices[1].y), 0.4, 1e-12);
  EXPECT_TRUE(SegmentClear(*s.scene, {0, 1}, {9, 1}, 0.5));
  EXPECT_FALSE(SegmentClear(*s.scene, {0, 0.2}, {9, 0.2}, 0.3));
}

}  // namespace
}  // namespace tebvs
