// The anchor matching of AdmmCoordinator::Attach (admm/anchor_match.h).
#include "admm/anchor_match.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace tebvs {
namespace {

// v + d, wrapping around (a NaN coordinate's cell is the least int64_t).
int64_t Offset(int64_t v, int d) {
  return static_cast<int64_t>(static_cast<uint64_t>(v) +
                              static_cast<uint64_t>(static_cast<int64_t>(d)));
}

}  // namespace

void AnchorMatcher::Clear() { items_.clear(); }

void AnchorMatcher::Add(const char* term, int component, int obstacle,
                        int place, const Pose2& anchor) {
  items_.push_back({term, anchor,
                    ColumnKey{TermHashOf(term), component, obstacle, place,
                              Cell(anchor.x())},
                    Cell(anchor.y())});
}

void AnchorMatcher::Finish() {
  // A hash table of the columns at most half full, then the items grouped by
  // column (a counting sort: ascending within each), each column sorted by
  // (cell y, item).
  const size_t n = items_.size();
  size_t capacity = 16;
  while (capacity < 2 * n) capacity *= 2;
  mask_ = capacity - 1;
  slots_.assign(capacity, -1);
  columns_.clear();
  item_column_.resize(n);
  uint64_t group = 0;
  for (size_t i = 0; i < n; ++i) {
    const ColumnKey& k = items_[i].key;
    // Consecutive items mostly share a group (term, component, key, place).
    if (i == 0 || k.term_hash != items_[i - 1].key.term_hash ||
        k.component != items_[i - 1].key.component ||
        k.obstacle != items_[i - 1].key.obstacle ||
        k.place != items_[i - 1].key.place) {
      group = GroupHash(k.term_hash, k.component, k.obstacle, k.place);
    }
    const uint64_t h = ColumnHash(group, k.cx);
    uint64_t s = h & mask_;
    while (slots_[s] >= 0 &&
           !(columns_[slots_[s]].hash == h && columns_[slots_[s]].key == k)) {
      s = (s + 1) & mask_;
    }
    if (slots_[s] < 0) {
      slots_[s] = static_cast<int>(columns_.size());
      columns_.push_back({h, k, 0, 0, true});
    }
    const int id = slots_[s];
    item_column_[i] = id;
    ++columns_[id].end;  // the count, for now
  }
  int begin = 0;
  for (Column& c : columns_) {
    const int count = c.end;
    c.begin = c.end = begin;
    begin += count;
  }
  entries_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Item& it = items_[i];
    Column& column = columns_[item_column_[i]];
    column.moderate = column.moderate && std::abs(it.anchor.x()) < 1e300 &&
                      std::abs(it.anchor.y()) < 1e300 &&
                      std::abs(it.anchor.theta()) < 1e300;
    entries_[column.end++] = {it.cy,         static_cast<int>(i),
                              it.term,       it.anchor.x(),
                              it.anchor.y(), it.anchor.theta()};
  }
  auto by_cell = [](const Entry& a, const Entry& b) {
    return a.cy < b.cy || (a.cy == b.cy && a.index < b.index);
  };
  for (const Column& c : columns_) {
    Entry* first = entries_.data() + c.begin;
    Entry* last = entries_.data() + c.end;
    if (std::is_sorted(first, last, by_cell)) continue;
    if (last - first <= 16) {
      // Insertion sort (the items are ascending: stable by cell y).
      for (Entry* i = first + 1; i < last; ++i) {
        const Entry e = *i;
        Entry* j = i;
        for (; j > first && by_cell(e, *(j - 1)); --j) *j = *(j - 1);
        *j = e;
      }
    } else {
      std::sort(first, last, by_cell);
    }
  }
  candidates_.resize(n);
  for (ColumnsCache& c : columns_cache_) c.valid = false;
}

const int* AnchorMatcher::ColumnsAround(uint64_t group, const ColumnKey& key) {
  // A component's group recurs every few components, its anchor cell x
  // changes slowly along the band: a small cache per group.
  ColumnsCache& c = columns_cache_[group & (kColumnsCache - 1)];
  if (c.valid && c.key == key) return c.columns;
  ColumnKey k = key;
  for (int i = -1; i <= 1; ++i) {
    k.cx = Offset(key.cx, i);
    const Column* column = Find(ColumnHash(group, k.cx), k);
    c.columns[i + 1] =
        column != nullptr ? static_cast<int>(column - columns_.data()) : -1;
  }
  c.key = key;
  c.valid = true;
  return c.columns;
}

namespace {

// The first of the entries [e, end) (ascending in cell y) at cell y `y` or
// above.
template <typename Entry>
const Entry* FirstAtLeast(const Entry* e, const Entry* end, int64_t y) {
  if (end - e > 8) {
    return std::lower_bound(
        e, end, y, [](const Entry& entry, int64_t v) { return entry.cy < v; });
  }
  while (e < end && e->cy < y) ++e;
  return e;
}

// The offset from `v` to the nearest edge of the anchor cells [lo, hi]
// (their coordinates c with lo <= Cell(c) <= hi: lo kRadius <= c < (hi + 1)
// kRadius, exactly for cells below 2^52), 0 inside, rounded as Gather
// rounds an entry's offset. Rounding is monotonic: an entry c at or beyond
// the lower edge e > v has c - v >= e - v, so its rounded offset and square
// are at least these; likewise below the upper edge. Its planar distance is
// therefore at least the sum of two such squares.
double EdgeOffset(int64_t lo, int64_t hi, double v) {
  const double low = static_cast<double>(lo) * AnchorMatcher::kRadius;
  const double high = static_cast<double>(hi + 1) * AnchorMatcher::kRadius;
  if (low > v) return low - v;
  if (high <= v) return high - v;
  return 0.0;
}

}  // namespace

int AnchorMatcher::Segments(uint64_t group, const ColumnKey& key,
                            const Pose2& a, int64_t cy, bool prune,
                            Segment* segments) {
  const int64_t y_low = Offset(cy, -1), y_high = Offset(cy, 1);
  const int* columns = ColumnsAround(group, key);
  // The entries to visit as (first, stop): each column's from cell y y_low
  // to y_high. The order is the old scan's (cell x, then cell y and item);
  // when pruning, where it does not change the outcome, the anchor's own
  // cells come first (the nearest is most likely there, and every later
  // candidate then meets a tight cut).
  // When pruning, each segment but the anchor's own cell also has a lower
  // bound of its entries' planar distances: a segment whose bound is above
  // the cut holds no candidate (each of its entries would be pruned as
  // `planar > cut` in Gather), so it is left out whole.
  int num_segments = 0;
  const bool own_first = prune && y_low < cy && cy < y_high;
  // Bounds only where no entry left out could have turned up a NaN planar
  // distance or a heading difference that is not finite (which must reach
  // the fallback): a column whose values are all below 1e300 in magnitude,
  // an anchor too, its position well inside the range where the cells'
  // edges k kRadius are exact.
  const bool bounded = own_first && std::abs(a.x()) < 1e12 &&
                       std::abs(a.y()) < 1e12 && std::abs(a.theta()) < 1e300;
  auto add = [&](int i, bool own_part) {
    if (columns[i] < 0) return;
    const Column* column = &columns_[columns[i]];
    const Entry* begin = entries_.data() + column->begin;
    const Entry* end = entries_.data() + column->end;
    const Entry* low = FirstAtLeast(begin, end, y_low);
    const int64_t x = column->key.cx;
    const bool known = bounded && column->moderate;
    if (own_part) {
      const Entry* own = FirstAtLeast(low, end, cy);
      const Entry* high = FirstAtLeast(own, end, y_high);
      segments[num_segments++] = {own, high, x, 0.0};
      const double above = known ? EdgeOffset(y_high, y_high, a.y()) : 0.0;
      const double below = known ? EdgeOffset(y_low, y_low, a.y()) : 0.0;
      segments[num_segments++] = {high, end, x, above * above};
      segments[num_segments++] = {low, own, x, below * below};
    } else {
      const double side = known ? EdgeOffset(x, x, a.x()) : 0.0;
      segments[num_segments++] = {low, end, x, side * side};
    }
  };
  if (own_first) {
    add(1, true);
    add(0, false);
    add(2, false);
  } else {
    for (int i = 0; i < 3; ++i) add(i, false);
  }
  return num_segments;
}

bool AnchorMatcher::Gather(uint64_t group, const ColumnKey& key,
                           const char* term, const Pose2& a, int64_t cy,
                           double heading_scale, bool prune, double* least) {
  num_candidates_ = 0;
  *least = std::numeric_limits<double>::infinity();
  double cut = *least;
  const double radius2 = kRadius * kRadius * (1.0 + 1e-9);
  const int64_t y_high = Offset(cy, 1);
  Segment segments[5];
  const int num_segments = Segments(group, key, a, cy, prune, segments);
  for (int g = 0; g < num_segments; ++g) {
    if (segments[g].bound > cut && segments[g].bound > 1e-200) continue;
    const int64_t x = segments[g].cx;
    for (const Entry* e = segments[g].first;
         e < segments[g].stop && e->cy <= y_high; ++e) {
      if (e->term != term && std::string_view(e->term) != term) continue;
      const double dx = e->x - a.x(), dy = e->y - a.y();
      const double planar = dx * dx + dy * dy;
      if (planar > radius2) continue;  // surely at or beyond kRadius
      const double turn = e->theta - a.theta();
      if (prune) {
        if (std::isnan(planar) || !std::isfinite(turn)) return false;
        // The full squared distance is at least the planar one.
        if (planar > cut && planar > 1e-200) continue;
      }
      const double dh = heading_scale * NormalizeAngle(turn);
      const double squared = planar + dh * dh;
      // Surely at or beyond kRadius (NaN passes, as in the hypot test).
      if (squared > radius2) continue;
      if (prune) {
        if (squared > cut && squared > 1e-200) continue;
        if (squared < *least) {
          *least = squared;
          cut = squared * (1.0 + 1e-9);
        }
      }
      candidates_[num_candidates_++] = {e->index, x,  e->cy,  dx,
                                        dy,       dh, squared};
    }
  }
  return true;
}

int AnchorMatcher::Match(const char* term, int component, int obstacle,
                         bool by_place, const std::pair<double, int>* places,
                         int num_places, const Pose2& a, double heading_scale) {
  if (slots_.empty()) return -1;  // not built
  const size_t term_hash = TermHashOf(term);
  int best = -1;
  double best_d = kRadius, best_place = 0.0;
  std::tuple<int64_t, int64_t, int> best_order;
  const int passes = by_place ? num_places : 1;
  // Places come in ascending order unless one is NaN.
  bool ordered = true;
  for (int r = 0; r < passes && by_place; ++r)
    ordered = ordered && !std::isnan(places[r].first);
  // The distance is at least the planar one, so the 3 x 3 cells around the
  // anchor hold every candidate.
  const int64_t cx = Cell(a.x()), cy = Cell(a.y());
  for (int r = 0; r < passes; ++r) {
    const double place = by_place ? places[r].first : 0.0;
    const int pid = by_place ? places[r].second : -1;
    // best_place is a place already passed, so at most this one: once it is
    // nearer by more than 1e-12, no candidate of this or a later place wins.
    if (best >= 0 && ordered && place > best_place + 1e-12) break;
    // Within one place the outcome is the least (distance, cell x, y, item)
    // of its candidates within kRadius (with the incoming best if that is of
    // an equal place), whatever their order: a candidate whose squared
    // distance (positions and heading) is above an earlier or the least
    // one's by a margin far beyond the rounding of both (and not in the
    // underflow range) is surely farther than that one and cannot be the
    // least, so it is left out before its hypot. With a NaN among the
    // candidates (a NaN distance never compares, so the outcome depends on
    // their order) or a heading scale that is not finite, every one is kept.
    const uint64_t group = GroupHash(term_hash, component, obstacle, pid);
    const ColumnKey key{term_hash, component, obstacle, pid, cx};
    double least = 0;
    // (A NaN place never compares either: with one, the old scan's order
    // decides, so nothing is pruned.)
    bool prune = std::isfinite(heading_scale) && !std::isnan(place);
    if (!(prune &&
          Gather(group, key, term, a, cy, heading_scale, true, &least))) {
      prune = false;
      Gather(group, key, term, a, cy, heading_scale, false, &least);
    }
    const double cut = least * (1.0 + 1e-9);
    for (int i = 0; i < num_candidates_; ++i) {
      const Candidate& c = candidates_[i];
      if (prune && c.squared > cut && c.squared > 1e-200) continue;
      // The full distance is at least the planar one: beyond the best so far
      // when this place is no nearer (such a candidate cannot win below).
      if (best >= 0 && place >= best_place - 1e-12 &&
          SurelyBeyond(c.dx, c.dy, best_d))
        continue;
      const double d = std::hypot(std::hypot(c.dx, c.dy), c.dh);
      if (d >= kRadius) continue;
      // Equal places and distances (costmap cells on a grid, seen from one
      // anchor; poses repeated in the band): the first in the order of a
      // scan by anchor cell and then item, whatever the place.
      const bool same_place = place <= best_place + 1e-12;
      if (best < 0 || place < best_place - 1e-12 ||
          (same_place && d < best_d) ||
          (same_place && d == best_d &&
           std::tie(c.cx, c.cy, c.index) < best_order)) {
        best_place = place;
        best_d = d;
        best = c.index;
        best_order = {c.cx, c.cy, c.index};
      }
    }
  }
  return best;
}

}  // namespace tebvs
