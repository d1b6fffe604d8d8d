// Storage for a problem's cost functions (internal to the library): a bump
// allocator over chunks that are kept when it is rewound, so a plan's problem
// builds (2-4 per plan, docs/design.md "Speed (issue 17)") place their cost
// functions in the same memory instead of one malloc and one free per block.
// The cost functions are destroyed in place (their virtual destructor); the
// owner rewinds the arena only once all of them are gone.
#ifndef TEBVS_COSTS_COST_ARENA_H_
#define TEBVS_COSTS_COST_ARENA_H_

#include <cstddef>
#include <memory>
#include <vector>

namespace ceres {
class CostFunction;
}

namespace tebvs {

class WindowJacobianCost;

class CostArena {
 public:
  // Below glibc's mmap threshold (128 KiB): a chunk comes from the heap, and
  // the heap keeps its pages across plans (an mmap'd chunk would fault its
  // pages in again at every plan).
  static constexpr size_t kChunkBytes = 32 * 1024;

  // `bytes` aligned to `align` (at most alignof(std::max_align_t)).
  void* Allocate(size_t bytes, size_t align) {
    for (;;) {
      if (chunk_ < chunks_.size()) {
        const size_t at = (used_ + align - 1) / align * align;
        if (at + bytes <= chunks_[chunk_].size) {
          used_ = at + bytes;
          return chunks_[chunk_].data.get() + at;
        }
        ++chunk_;
        used_ = 0;
        continue;
      }
      const size_t size = bytes > kChunkBytes ? bytes : kChunkBytes;
      chunks_.push_back({std::make_unique<char[]>(size), size});
    }
  }
  // Whether `p` was allocated here.
  bool Owns(const void* p) const {
    const char* c = static_cast<const char*>(p);
    for (const Chunk& k : chunks_) {
      if (c >= k.data.get() && c < k.data.get() + k.size) return true;
    }
    return false;
  }
  // Forgets every allocation and keeps the chunks.
  void Rewind() {
    chunk_ = 0;
    used_ = 0;
    noted_cost_ = nullptr;
    noted_window_ = nullptr;
  }
  // The cost function just placed here is also `window` (MakePenaltyCost);
  // TakeWindow gives it back for that cost function only, once.
  void NoteWindow(const ceres::CostFunction* cost,
                  const WindowJacobianCost* window) {
    noted_cost_ = cost;
    noted_window_ = window;
  }
  const WindowJacobianCost* TakeWindow(const ceres::CostFunction* cost) {
    if (cost == nullptr || cost != noted_cost_) return nullptr;
    noted_cost_ = nullptr;
    return noted_window_;
  }

 private:
  struct Chunk {
    std::unique_ptr<char[]> data;
    size_t size = 0;
  };
  std::vector<Chunk> chunks_;
  size_t chunk_ = 0;  // the chunk being filled
  size_t used_ = 0;   // bytes of it in use
  const ceres::CostFunction* noted_cost_ = nullptr;
  const WindowJacobianCost* noted_window_ = nullptr;
};

}  // namespace tebvs

#endif  // TEBVS_COSTS_COST_ARENA_H_
