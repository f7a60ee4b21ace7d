#pragma once
// Open list of the subgoal-graph searches: a binary heap in SearchHeapOrder (least f
// first, ties toward larger g) that makes exactly the moves of std::push_heap and
// std::pop_heap (libstdc++'s sift-down-to-a-leaf, then sift-up), so entries of equal
// key leave in the same order as with the standard algorithms and search results do
// not change. What differs is cost: the sift-down picks its child without a branch
// (that unpredictable branch was most of a pop's time) and a push calls nothing.
//
// Entry needs members f and g (double) and is copied by value. The heap lives for one
// search and starts empty; its storage is a vector kept by the caller (in a query
// workspace), so that searches after the first allocate nothing.

#include <cstddef>
#include <vector>

namespace sgrl::detail {

template <class Entry>
class SearchHeap {
 public:
  explicit SearchHeap(std::vector<Entry>& storage) : storage_(storage) {}

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  void clear() { size_ = 0; }
  /// Least entry (precondition: !empty()).
  const Entry& top() const { return storage_[0]; }

  void push(const Entry& entry) {
    if (size_ == storage_.size()) [[unlikely]]
      storage_.resize(storage_.size() * 2 + 64);
    Entry* const heap = storage_.data();
    std::ptrdiff_t hole = static_cast<std::ptrdiff_t>(size_++);
    while (hole > 0) {
      const std::ptrdiff_t parent = (hole - 1) / 2;
      if (!worse(heap[parent], entry)) break;
      heap[hole] = heap[parent];
      hole = parent;
    }
    heap[hole] = entry;
  }

  /// Removes and returns the least entry (precondition: !empty()).
  [[gnu::always_inline]] Entry pop() {
    Entry* const heap = storage_.data();
    const Entry least = heap[0];
    const std::ptrdiff_t length = static_cast<std::ptrdiff_t>(--size_);
    if (length == 0) return least;
    const Entry last = heap[length];
    // Move the hole from the root down to a leaf along the better children...
    std::ptrdiff_t hole = 0, child = 0;
    while (child < (length - 1) / 2) {
      child = 2 * (child + 1);
      child -= static_cast<std::ptrdiff_t>(worse(heap[child], heap[child - 1]));
      heap[hole] = heap[child];
      hole = child;
    }
    if ((length & 1) == 0 && child == (length - 2) / 2) {
      child = 2 * (child + 1);
      heap[hole] = heap[child - 1];
      hole = child - 1;
    }
    // ...then let the former last entry rise from there.
    std::ptrdiff_t parent = (hole - 1) / 2;
    while (hole > 0 && worse(heap[parent], last)) {
      heap[hole] = heap[parent];
      hole = parent;
      parent = (hole - 1) / 2;
    }
    heap[hole] = last;
    return least;
  }

 private:
  /// SearchHeapOrder: a leaves after b. Bitwise operators keep it free of branches.
  static bool worse(const Entry& a, const Entry& b) {
    return static_cast<bool>(static_cast<int>(a.f > b.f) | (static_cast<int>(a.f == b.f) & static_cast<int>(a.g < b.g)));
  }

  std::vector<Entry>& storage_;  // capacity only; entries [0, size_) form the heap
  std::size_t size_ = 0;
};

}  // namespace sgrl::detail
