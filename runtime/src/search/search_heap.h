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

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sgrl/detail/portability.h"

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
  SGRL_FORCE_INLINE Entry pop() {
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
    return static_cast<bool>(static_cast<int>(a.f > b.f) |
                             (static_cast<int>(a.f == b.f) & static_cast<int>(a.g < b.g)));
  }

  std::vector<Entry>& storage_;  // capacity only; entries [0, size_) form the heap
  std::size_t size_ = 0;
};

}  // namespace sgrl::detail

namespace sgrl::detail {

/// Open list of the two-level subgoal graph query: a 4-ary min-heap of 128-bit integer
/// keys (f's bits, then a tie-break, then the node id; see makeKey). One integer compare
/// orders two entries, and four children per level halve the depth of a pop, whose
/// sift-down is a chain of dependent loads and compares (the query's main cost). A pop
/// moves the hole to a leaf along the least children and lets the last entry rise from
/// there. The four slots after the last entry always hold kSentinel (greater than every
/// key), so a level's four children are compared without bounds checks.
class QuadKeyHeap {
 public:
  using Key = UInt128;  // sgrl/detail/portability.h
  static constexpr Key kSentinel = ~Key{};

  /// Orders by f (>= 0, finite), then by tie (>= 0, finite; smaller first), then by node.
  static Key makeKey(double f, float tie, std::uint32_t node) {
    const std::uint64_t low = (std::uint64_t{std::bit_cast<std::uint32_t>(tie)} << 32) | node;
    return makeUInt128(std::bit_cast<std::uint64_t>(f), low);
  }
  static std::uint32_t nodeOf(Key key) { return static_cast<std::uint32_t>(low64(key)); }

  explicit QuadKeyHeap(std::vector<Key>& storage) : storage_(storage) {
    if (storage_.size() < kSlack + 1) storage_.resize(64, kSentinel);
    for (std::size_t i = 0; i < kSlack; ++i) storage_[i] = kSentinel;
  }

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  /// Least key (precondition: !empty()).
  Key top() const { return storage_[0]; }

  void push(Key key) {
    if (size_ + kSlack + 1 > storage_.size()) [[unlikely]]
      storage_.resize(storage_.size() * 2, kSentinel);
    Key* const heap = storage_.data();
    std::size_t hole = size_++;
    heap[size_ + kSlack - 1] = kSentinel;
    while (hole > 0) {
      const std::size_t parent = (hole - 1) / 4;
      if (heap[parent] <= key) break;
      heap[hole] = heap[parent];
      hole = parent;
    }
    heap[hole] = key;
  }

  /// Removes and returns the least key (precondition: !empty()).
  SGRL_FORCE_INLINE Key pop() {
    Key* const heap = storage_.data();
    const Key least = heap[0];
    const std::size_t length = --size_;
    const Key last = heap[length];
    heap[length] = kSentinel;
    if (length != 0) refillRoot(last);
    return least;
  }
  /// pop() then push(key) in one pass (precondition: !empty()).
  SGRL_FORCE_INLINE Key replaceTop(Key key) {
    const Key least = storage_[0];
    refillRoot(key);
    return least;
  }

 private:
  /// Fills the root's hole with key (key rises from the leaf the hole sinks to).
  SGRL_FORCE_INLINE void refillRoot(Key key) {
    Key* const heap = storage_.data();
    const std::size_t length = size_;
    std::size_t hole = 0;
    for (std::size_t child = 1; child < length; child = 4 * hole + 1) {
      const Key* const c = heap + child;
      const Key a = c[0], b = c[1], d = c[2], e = c[3];
      // Selections by masks: a compiler may turn ?: on 128-bit values into branches,
      // and these outcomes are coin flips.
      const std::size_t bLess = b < a, eLess = e < d;
      const Key ab = select(bLess, b, a), de = select(eLess, e, d);
      const std::size_t right = de < ab;
      const std::size_t pick = bLess ^ ((bLess ^ (2 + eLess)) & (0 - right));
      heap[hole] = select(right, de, ab);
      hole = child + pick;
    }
    while (hole > 0) {
      const std::size_t parent = (hole - 1) / 4;
      if (!(key < heap[parent])) break;
      heap[hole] = heap[parent];
      hole = parent;
    }
    heap[hole] = key;
  }

  /// yes (0 or 1) ? x : y, without a branch.
  static Key select(std::size_t yes, Key x, Key y) { return y ^ ((x ^ y) & maskOf(Key{}, yes)); }
  static constexpr std::size_t kSlack = 4;  // sentinel slots kept after the last entry
  std::vector<Key>& storage_;               // capacity only; keys [0, size_) form the heap
  std::size_t size_ = 0;
};

}  // namespace sgrl::detail
