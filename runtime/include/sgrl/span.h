#pragma once
// sgrl::Span<T>: a non-owning view of contiguous elements (a pointer and a count), the
// type the public headers take and return wherever they would use std::span.
//
// Why not std::span: std::span is C++20, and the public headers of the runtime must
// compile in a C++17 translation unit, since many games and engines still build as
// C++17 (the runtime's own sources may use C++20). Span is the small subset the API
// needs and nothing more: no static extent, no byte views.
//
// What converts to a Span implicitly (as with std::span, the caller keeps the storage
// alive while the Span is used):
//   - std::vector<U>, std::array<U, N> and C arrays U[N], const or not, where U* converts
//     to T* as array pointers (so U is T or T is const U);
//   - another Span<U> under the same rule (Span<double> -> Span<const double>);
//   - in C++20 translation units, a std::span<U, N>; and a Span converts back to
//     std::span<T> (std::span also accepts a Span as a contiguous range), so callers
//     written against std::span keep compiling. These two members are the only part
//     that depends on the standard; the layout (pointer, count) is the same in both.
// Span(pointer, count) makes one from raw storage.
//
//     void normalise(sgrl::Span<const double> raw, sgrl::Span<double> out);
//     std::vector<double> in(6), out(6);
//     normalise(in, out);                         // vectors convert
//     double buffer[6];
//     normalise(in, {buffer, 3});                 // or a pointer and a count
//     normalise(sgrl::Span<const double>(in).subspan(0, 3), buffer);
//
// Element access does no bounds check (assert in debug builds), like std::span.

#include <array>
#include <cassert>
#include <cstddef>
#include <type_traits>
#include <vector>

// The std::span bridge is compiled where the standard library has std::span (checked
// with the library's feature macro, which also works where __cplusplus is not updated).
#if __has_include(<version>)
#include <version>
#endif
#if defined(__cpp_lib_span) && __cpp_lib_span >= 202002L
#include <span>
#define SGRL_SPAN_HAS_STD_SPAN 1
#else
#define SGRL_SPAN_HAS_STD_SPAN 0
#endif

namespace sgrl {

template <class T>
class Span {
  // U converts to T as elements of an array: U is T, or T is const U (no derived-to-base).
  template <class U>
  using EnableIfCompatible = std::enable_if_t<std::is_convertible<U (*)[], T (*)[]>::value, int>;

 public:
  using element_type = T;
  using value_type = std::remove_cv_t<T>;
  using size_type = std::size_t;
  using difference_type = std::ptrdiff_t;
  using pointer = T*;
  using const_pointer = const T*;
  using reference = T&;
  using const_reference = const T&;
  using iterator = T*;
  /// subspan(offset) without a count: to the end.
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  constexpr Span() noexcept = default;
  constexpr Span(T* data, std::size_t size) noexcept : data_(data), size_(size) {}

  template <class U, std::size_t N, EnableIfCompatible<U> = 0>
  constexpr Span(U (&array)[N]) noexcept : data_(array), size_(N) {}
  template <class U, std::size_t N, EnableIfCompatible<U> = 0>
  constexpr Span(std::array<U, N>& array) noexcept : data_(array.data()), size_(N) {}
  template <class U, std::size_t N, EnableIfCompatible<const U> = 0>
  constexpr Span(const std::array<U, N>& array) noexcept : data_(array.data()), size_(N) {}
  template <class U, class Allocator, EnableIfCompatible<U> = 0>
  Span(std::vector<U, Allocator>& vector) noexcept : data_(vector.data()), size_(vector.size()) {}
  template <class U, class Allocator, EnableIfCompatible<const U> = 0>
  Span(const std::vector<U, Allocator>& vector) noexcept : data_(vector.data()), size_(vector.size()) {}
  template <class U, EnableIfCompatible<U> = 0>
  constexpr Span(const Span<U>& other) noexcept : data_(other.data()), size_(other.size()) {}

#if SGRL_SPAN_HAS_STD_SPAN
  template <class U, std::size_t N, EnableIfCompatible<U> = 0>
  constexpr Span(std::span<U, N> other) noexcept : data_(other.data()), size_(other.size()) {}
  constexpr operator std::span<T>() const noexcept { return std::span<T>(data_, size_); }
#endif

  constexpr T* data() const noexcept { return data_; }
  constexpr std::size_t size() const noexcept { return size_; }
  constexpr bool empty() const noexcept { return size_ == 0; }

  constexpr T& operator[](std::size_t i) const {
    assert(i < size_);
    return data_[i];
  }
  constexpr T& front() const {
    assert(size_ > 0);
    return data_[0];
  }
  constexpr T& back() const {
    assert(size_ > 0);
    return data_[size_ - 1];
  }
  constexpr T* begin() const noexcept { return data_; }
  constexpr T* end() const noexcept { return data_ + size_; }

  /// count elements from offset (offset <= size(); offset + count <= size() unless
  /// count is npos: the rest).
  constexpr Span subspan(std::size_t offset, std::size_t count = npos) const {
    assert(offset <= size_);
    assert(count == npos || count <= size_ - offset);
    return Span(data_ + offset, count == npos ? size_ - offset : count);
  }
  /// The first / last count elements (count <= size()).
  constexpr Span first(std::size_t count) const {
    assert(count <= size_);
    return Span(data_, count);
  }
  constexpr Span last(std::size_t count) const {
    assert(count <= size_);
    return Span(data_ + (size_ - count), count);
  }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace sgrl
