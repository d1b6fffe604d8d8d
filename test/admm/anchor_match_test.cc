// AnchorMatcher (the matching of AdmmCoordinator::Attach) against the scan it
// replaced: the saved components sorted by (term hash, component, obstacle,
// place, anchor cell x, y, item), three binary searches per place and the
// candidates in that order. Anchors on a 0.05 m grid (equal distances), poses
// repeated, headings around the wrap, places within 1e-12 of each other, a
// term of another pointer with the same text, NaN headings: the same item for
// every query.
#include "admm/anchor_match.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string_view>
#include <tuple>
#include <vector>

namespace tebvs {
namespace {

constexpr double kR = AnchorMatcher::kRadius;

struct SavedItem {
  const char* term;
  int component, obstacle, place;
  Pose2 anchor;
};

bool SurelyBeyond(double dx, double dy, double limit) {
  return dx * dx + dy * dy > limit * limit * (1.0 + 1e-9);
}

// The matching as Attach did it before AnchorMatcher (admm.cc at ef8e06b).
int ReferenceMatch(const std::vector<SavedItem>& saved, const char* term,
                   int component, int key, bool by_place,
                   const std::vector<std::pair<double, int>>& places,
                   const Pose2& a, double heading_scale) {
  struct CellEntry {
    size_t term_hash;
    int component, obstacle, place;
    int64_t cx, cy;
    int index;
  };
  auto by_key = [](const CellEntry& x, const CellEntry& y) {
    return std::tie(x.term_hash, x.component, x.obstacle, x.place, x.cx, x.cy,
                    x.index) < std::tie(y.term_hash, y.component, y.obstacle,
                                        y.place, y.cx, y.cy, y.index);
  };
  auto hash = [](const char* t) {
    return std::hash<std::string_view>()(std::string_view(t));
  };
  std::vector<CellEntry> cells;
  for (size_t i = 0; i < saved.size(); ++i) {
    const SavedItem& s = saved[i];
    cells.push_back({hash(s.term), s.component, s.obstacle, s.place,
                     AnchorMatcher::Cell(s.anchor.x()),
                     AnchorMatcher::Cell(s.anchor.y()), static_cast<int>(i)});
  }
  std::sort(cells.begin(), cells.end(), by_key);
  const size_t th = hash(term);
  int best = -1;
  double best_d = kR, best_place = 0.0;
  std::tuple<int64_t, int64_t, int> best_order;
  const int passes = by_place ? static_cast<int>(places.size()) : 1;
  const int64_t cx = AnchorMatcher::Cell(a.x()),
                cy = AnchorMatcher::Cell(a.y());
  for (int r = 0; r < passes; ++r) {
    const double place = by_place ? places[r].first : 0.0;
    const int pid = by_place ? places[r].second : -1;
    for (int64_t x = cx - 1; x <= cx + 1; ++x) {
      const CellEntry probe{th, component, key, pid, x, cy - 1, -1};
      auto it = std::lower_bound(cells.begin(), cells.end(), probe, by_key);
      for (; it != cells.end() && it->term_hash == th &&
             it->component == component && it->obstacle == key &&
             it->place == pid && it->cx == x && it->cy <= cy + 1;
           ++it) {
        const SavedItem& s = saved[it->index];
        if (s.term != term && std::string_view(s.term) != term) continue;
        const double dx = s.anchor.x() - a.x(), dy = s.anchor.y() - a.y();
        if (SurelyBeyond(dx, dy, kR)) continue;
        if (best >= 0 && place >= best_place - 1e-12 &&
            SurelyBeyond(dx, dy, best_d))
          continue;
        const double d = std::hypot(
            std::hypot(dx, dy),
            heading_scale * NormalizeAngle(s.anchor.theta() - a.theta()));
        if (d >= kR) continue;
        const bool same_place = place <= best_place + 1e-12;
        if (best < 0 || place < best_place - 1e-12 ||
            (same_place && d < best_d) ||
            (same_place && d == best_d &&
             std::tie(it->cx, it->cy, it->index) < best_order)) {
          best_place = place;
          best_d = d;
          best = it->index;
          best_order = {it->cx, it->cy, it->index};
        }
      }
    }
  }
  return best;
}

constexpr char kTermA[] = "velocity";
constexpr char kTermB[] = "obstacle";
// Another pointer, the same text as kTermA.
const char kTermA2[] = {'v', 'e', 'l', 'o', 'c', 'i', 't', 'y', '\0'};

struct Counts {
  int queries = 0, matched = 0, ties = 0;
};

// Random saved components and queries drawn from few values, so that
// distances and places tie.
void CompareRandom(unsigned seed, bool with_nan, double heading_scale,
                   Counts* counts) {
  std::mt19937 rng(seed);
  auto pick = [&](int n) {
    return std::uniform_int_distribution<int>(0, n - 1)(rng);
  };
  const char* terms[] = {kTermA, kTermB, kTermA2};
  const double headings[] = {0.0, 0.1, -0.1, 3.1, -3.1, 2 * kPi, 0.05};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto coordinate = [&] { return 0.05 * (pick(41) - 20); };  // [-1, 1]
  auto pose = [&] {
    Pose2 p(coordinate(), coordinate(), headings[pick(7)]);
    // (A NaN position has no defined cell: a NaN heading.)
    if (with_nan && pick(15) == 0) p = Pose2(p.x(), p.y(), nan);
    return p;
  };
  const int kPlaces = 4;
  std::vector<SavedItem> saved;
  const int n = 20 + pick(200);
  for (int i = 0; i < n; ++i) {
    SavedItem s;
    s.term = terms[pick(3)];
    s.component = pick(2);
    const int kind = pick(3);  // -1, a static place, a scene index
    s.obstacle = kind == 0 ? -1 : kind == 1 ? -2 : pick(3);
    s.place = kind == 1 ? pick(kPlaces) : -1;
    s.anchor = (i > 0 && pick(6) == 0) ? saved[pick(i)].anchor : pose();
    // A repeated pose of the same key (the text of kTermA under either
    // pointer).
    if (i > 0 && pick(8) == 0) {
      s = saved[pick(i)];
      if (s.term != kTermB) s.term = terms[2 * pick(2)];
    }
    saved.push_back(s);
  }
  AnchorMatcher matcher;
  // Built twice (buffers reused), the second time on these items.
  matcher.Clear();
  matcher.Add(kTermB, 0, -1, -1, Pose2(0, 0, 0));
  matcher.Finish();
  matcher.Clear();
  for (const SavedItem& s : saved)
    matcher.Add(s.term, s.component, s.obstacle, s.place, s.anchor);
  matcher.Finish();
  // Equal within 1e-12, and a chain equal step by step but not end to end.
  const double place_values[] = {0.0,  0.03,    0.03 + 1e-13,
                                 0.05, 0.8e-12, 1.6e-12};
  for (int q = 0; q < 300; ++q) {
    const char* term = terms[pick(3)];
    const int component = pick(2);
    const int kind = pick(3);
    const bool by_place = kind == 1;
    const int key = kind == 0 ? -1 : kind == 1 ? -2 : pick(3);
    std::vector<std::pair<double, int>> places;
    if (by_place) {
      const int m = pick(kPlaces + 1);
      for (int p = 0; p < m; ++p)
        places.push_back({place_values[pick(6)], pick(kPlaces)});
      std::sort(places.begin(), places.end());
    }
    // Near a saved anchor (equal distances on the grid) or anywhere.
    Pose2 a = pick(2) == 0 ? saved[pick(n)].anchor : pose();
    if (pick(3) == 0) a = Pose2(a.x() + 0.05, a.y() - 0.05, a.theta() + 0.1);
    const int want = ReferenceMatch(saved, term, component, key, by_place,
                                    places, a, heading_scale);
    const int got =
        matcher.Match(term, component, key, by_place, places.data(),
                      static_cast<int>(places.size()), a, heading_scale);
    ASSERT_EQ(got, want) << "seed " << seed << " query " << q;
    ++counts->queries;
    if (want >= 0) {
      ++counts->matched;
      // Another saved item of the same key at the same distance: the tie
      // rule decided.
      for (int i = 0; i < n; ++i) {
        const SavedItem& s = saved[i];
        if (i != want && s.anchor.x() == saved[want].anchor.x() &&
            s.anchor.y() == saved[want].anchor.y() &&
            s.anchor.theta() == saved[want].anchor.theta() &&
            std::string_view(s.term) == term && s.component == component &&
            s.obstacle == key && s.place == saved[want].place) {
          ++counts->ties;
          break;
        }
      }
    }
  }
}

TEST(AnchorMatcher, SameItemAsTheSortedScan) {
  Counts counts;
  for (unsigned seed = 1; seed <= 60; ++seed)
    CompareRandom(seed, false, 1.0 + 0.25 * (seed % 3), &counts);
  // The queries met matches and ties, not only misses.
  EXPECT_GT(counts.matched, counts.queries / 4);
  EXPECT_GT(counts.ties, 100);
}

TEST(AnchorMatcher, SameItemWithNanHeadings) {
  Counts counts;
  for (unsigned seed = 100; seed <= 140; ++seed)
    CompareRandom(seed, true, 0.8, &counts);
  EXPECT_GT(counts.matched, counts.queries / 4);
}

TEST(AnchorMatcher, SameItemWithAnInfiniteHeadingScale) {
  Counts counts;
  for (unsigned seed = 200; seed <= 210; ++seed)
    CompareRandom(seed, false, std::numeric_limits<double>::infinity(),
                  &counts);
  EXPECT_GT(counts.matched, 0);
}

// Hand-made: the nearer place wins over a nearer anchor; equal places (within
// 1e-12) go by distance; equal distances by (cell x, y, item).
// A NaN place distance never compares: the old scan's order decides (the
// first candidate met), so the matcher prunes nothing there (review: it took
// the nearest).
TEST(AnchorMatcher, SameItemWithANanPlace) {
  const std::vector<SavedItem> saved = {
      {kTermB, 0, -2, 0, Pose2(0.30, 0.0, 0.0)},
      {kTermB, 0, -2, 0, Pose2(0.01, 0.0, 0.0)},
  };
  AnchorMatcher m;
  m.Clear();
  for (const SavedItem& s : saved)
    m.Add(s.term, s.component, s.obstacle, s.place, s.anchor);
  m.Finish();
  const std::vector<std::pair<double, int>> places = {{std::nan(""), 0}};
  const Pose2 a(0.0, 0.0, 0.0);
  const int want = ReferenceMatch(saved, kTermB, 0, -2, true, places, a, 1.0);
  EXPECT_EQ(want, 0);
  EXPECT_EQ(m.Match(kTermB, 0, -2, true, places.data(), 1, a, 1.0), want);
}

TEST(AnchorMatcher, PlaceFirstThenDistanceThenOrder) {
  AnchorMatcher m;
  m.Clear();
  m.Add(kTermB, 0, -2, 0, Pose2(0.30, 0.0, 0.0));   // 0: place 0, far
  m.Add(kTermB, 0, -2, 1, Pose2(0.01, 0.0, 0.0));   // 1: place 1, near
  m.Add(kTermB, 0, -2, 2, Pose2(0.20, 0.0, 0.0));   // 2: place 2
  m.Add(kTermA, 0, -1, -1, Pose2(0.1, 0.0, 0.0));   // 3
  m.Add(kTermA, 0, -1, -1, Pose2(-0.1, 0.0, 0.0));  // 4: cell x -1
  m.Add(kTermA, 0, -1, -1, Pose2(0.1, 0.0, 0.0));   // 5: as 3, later
  m.Finish();
  const Pose2 a(0.0, 0.0, 0.0);
  std::vector<std::pair<double, int>> places = {{0.01, 0}, {0.02, 1}};
  EXPECT_EQ(m.Match(kTermB, 0, -2, true, places.data(), 2, a, 1.0), 0);
  places = {{0.01, 0}, {0.01 + 1e-13, 1}};
  EXPECT_EQ(m.Match(kTermB, 0, -2, true, places.data(), 2, a, 1.0), 1);
  places = {{0.0, 2}, {0.01, 1}};
  EXPECT_EQ(m.Match(kTermB, 0, -2, true, places.data(), 2, a, 1.0), 2);
  EXPECT_EQ(m.Match(kTermB, 0, -2, true, places.data(), 0, a, 1.0), -1);
  // Equal distances 0.1: cell x -1 first.
  EXPECT_EQ(m.Match(kTermA, 0, -1, false, nullptr, 0, a, 1.0), 4);
  EXPECT_EQ(m.Match(kTermA2, 0, -1, false, nullptr, 0, a, 1.0), 4);
  EXPECT_EQ(m.Match(kTermA, 0, -1, false, nullptr, 0, Pose2(0.1, 0, 0), 1.0),
            3);
  // Heading counts: 0.3 rad at scale 2 is 0.6 m, beyond the radius.
  EXPECT_EQ(m.Match(kTermA, 0, -1, false, nullptr, 0, Pose2(0.1, 0, 0.3), 2.0),
            -1);
  EXPECT_EQ(m.Match(kTermA, 1, -1, false, nullptr, 0, a, 1.0), -1);
}

}  // namespace
}  // namespace tebvs
