// The matching of a rebuilt problem's split components to the saved ones
// (AdmmCoordinator::Attach; internal). A component takes the state of the
// saved component of its term, component index and obstacle key whose anchor
// pose is nearest (within kRadius, positions and heading_scale * heading),
// a static obstacle's components looking among the saved places near their
// obstacle's, nearest place first.
#ifndef TEBVS_ADMM_ANCHOR_MATCH_H_
#define TEBVS_ADMM_ANCHOR_MATCH_H_

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "core/se2.h"

namespace tebvs {

class AnchorMatcher {
 public:
  static constexpr double kRadius = 0.5;  // m: farther anchors never match

  // Whether |(dx, dy)| (as std::hypot rounds it) is surely above `limit`: the
  // squared sum is tested with a margin far above its rounding error, so a
  // pair this rejects would fail the hypot test too, and one it passes gets
  // it.
  static bool SurelyBeyond(double dx, double dy, double limit) {
    return dx * dx + dy * dy > limit * limit * (1.0 + 1e-9);
  }

  // The kRadius cell of a coordinate.
  static int64_t Cell(double v) {
    return static_cast<int64_t>(std::floor(v / kRadius));
  }

  // Files the saved components: item i is the i-th Add since Clear. `term` is
  // a term table literal (compared by pointer, then by text); `obstacle` the
  // key a component is matched by (a scene index, or the static obstacles'
  // key with `place`, a saved place id; -1 otherwise).
  void Clear();
  void Add(const char* term, int component, int obstacle, int place,
           const Pose2& anchor);
  // Builds the index (after the Adds, before Match). No allocation once the
  // buffers have grown.
  void Finish();

  // The saved item a component of `term`, `component`, `obstacle` key and
  // `anchor` takes its state from, or -1: the one of the nearest anchor
  // (distance below kRadius). With `by_place`, the candidates are the items
  // of each place in places[0, num_places) ((place distance, place id),
  // ascending) in turn, and one of a nearer place (by more than 1e-12) wins
  // first; without, the items of place -1. Equal places and distances: the
  // least (anchor cell x, y, item), whatever the place.
  //
  // The same outcome as visiting the candidates in the order of the cells
  // (x, y) of the 3 x 3 around the anchor's and of the items, each place in
  // turn, and taking a candidate when its place is nearer by more than 1e-12,
  // or equal within 1e-12 and its (distance, cell x, y, item) less than the
  // best's (test/admm/anchor_match_test.cc holds that scan).
  int Match(const char* term, int component, int obstacle, bool by_place,
            const std::pair<double, int>* places, int num_places,
            const Pose2& anchor, double heading_scale);

 private:
  // A column of the index: the items of one (term hash, component, obstacle,
  // place, anchor cell x), ascending in (cell y, item), in
  // entries_[begin, end).
  struct ColumnKey {
    size_t term_hash;
    int component, obstacle, place;
    int64_t cx;
    bool operator==(const ColumnKey& o) const {
      return term_hash == o.term_hash && component == o.component &&
             obstacle == o.obstacle && place == o.place && cx == o.cx;
    }
  };
  struct Column {
    uint64_t hash;
    ColumnKey key;
    int begin, end;
    bool moderate;  // every entry's |x|, |y|, |theta| below 1e300
  };
  struct Item {
    const char* term;
    Pose2 anchor;
    ColumnKey key;
    int64_t cy;
  };
  struct Entry {
    int64_t cy;
    int index;  // the item
    const char* term;
    double x, y, theta;
  };
  // A candidate of one place: its item, anchor cell, offsets and squared
  // distance.
  struct Candidate {
    int index;
    int64_t cx, cy;
    double dx, dy, dh, squared;
  };
  static uint64_t Mix(uint64_t h, uint64_t v) {
    h = (h ^ v) * 0x9E3779B97F4A7C15ull;
    return h ^ (h >> 32);
  }
  static uint64_t GroupHash(size_t term_hash, int component, int obstacle,
                            int place) {
    uint64_t h = Mix(0x243F6A8885A308D3ull, term_hash);
    h = Mix(h, static_cast<uint32_t>(component));
    h = Mix(h, static_cast<uint32_t>(obstacle));
    return Mix(h, static_cast<uint32_t>(place));
  }
  static uint64_t ColumnHash(uint64_t group, int64_t cx) {
    return Mix(group, static_cast<uint64_t>(cx));
  }
  // The column of `key` (hash `hash`), or nullptr.
  const Column* Find(uint64_t hash, const ColumnKey& key) const {
    for (uint64_t s = hash & mask_;; s = (s + 1) & mask_) {
      const int id = slots_[s];
      if (id < 0) return nullptr;
      const Column& c = columns_[id];
      if (c.hash == hash && c.key == key) return &c;
    }
  }
  // The columns of cell x - 1, x, x + 1 of `key`'s group (hash `group`;
  // nullptr: none).
  const int* ColumnsAround(uint64_t group, const ColumnKey& key);
  // The candidates of one place for a component of `term` at `a` (cells
  // `cx`, `cy`) in scan order into candidates_, and the least squared
  // distance among them. With `prune`, one surely farther than an earlier
  // one is left out; false (and nothing may be left out) when a NaN turns up.
  bool Gather(uint64_t group, const ColumnKey& key, const char* term,
              const Pose2& a, int64_t cy, double heading_scale, bool prune,
              double* least);
  // A run of entries Gather visits, with a lower bound of their planar
  // distances (0: none known).
  struct Segment {
    const Entry *first, *stop;
    int64_t cx;
    double bound;  // <= every entry's planar
  };
  // Gather's runs, in its visiting order, into `out` (at most 5); returns how
  // many.
  int Segments(uint64_t group, const ColumnKey& key, const Pose2& a, int64_t cy,
               bool prune, Segment* out);
  // std::hash of a term's text, remembered for the last pointer.
  size_t TermHashOf(const char* term) {
    if (term != last_term_) {
      last_term_ = term;
      last_hash_ = std::hash<std::string_view>()(std::string_view(term));
    }
    return last_hash_;
  }

  std::vector<Item> items_;
  std::vector<int> item_column_;
  std::vector<Column> columns_;
  std::vector<int> slots_;  // open addressing: column id, -1 empty
  uint64_t mask_ = 0;
  std::vector<Entry> entries_;
  std::vector<Candidate> candidates_;  // as many as items (no growth)
  int num_candidates_ = 0;
  struct ColumnsCache {
    ColumnKey key;
    int columns[3];  // ids into columns_, -1: none
    bool valid = false;
  };
  static constexpr int kColumnsCache = 16;
  ColumnsCache columns_cache_[kColumnsCache];
  const char* last_term_ = nullptr;
  size_t last_hash_ = 0;
};

}  // namespace tebvs

#endif  // TEBVS_ADMM_ANCHOR_MATCH_H_
