#pragma once
// The one place for compiler-specific code in sgrl. Not API: internal to the runtime.
//
// Every item has a standard C++ fallback, so any conforming compiler builds sgrl; the
// extensions only make the hot loops of the subgoal queries faster on GCC and Clang
// (MSVC's equivalents are written out where it has them, untested here):
//   SGRL_FORCE_INLINE        before a function: inline it even where the cost model would not
//   SGRL_LAMBDA_FORCE_INLINE after a lambda's parameter list: the same for a lambda
//   SGRL_RESTRICT            a pointer parameter that aliases no other (lets loops vectorise)
//   SGRL_PREFETCH_READ(p), SGRL_PREFETCH_WRITE(p)   a cache hint; no effect on results
//   detail::UInt128          an unsigned 128-bit integer: the compiler's where it has one,
//                            else UInt128Pair (two 64-bit halves, same order and bits)
// Define SGRL_NO_EXTENSIONS to build with the fallbacks only.

#include <cstdint>

#if !defined(SGRL_NO_EXTENSIONS) && (defined(__GNUC__) || defined(__clang__))
#define SGRL_FORCE_INLINE __attribute__((always_inline)) inline
#define SGRL_LAMBDA_FORCE_INLINE __attribute__((always_inline))
#define SGRL_RESTRICT __restrict
#define SGRL_PREFETCH_READ(address) __builtin_prefetch(address)
#define SGRL_PREFETCH_WRITE(address) __builtin_prefetch(address, 1)
#elif !defined(SGRL_NO_EXTENSIONS) && defined(_MSC_VER)
#define SGRL_FORCE_INLINE __forceinline
#define SGRL_LAMBDA_FORCE_INLINE
#define SGRL_RESTRICT __restrict
#define SGRL_PREFETCH_READ(address) ((void)(address))
#define SGRL_PREFETCH_WRITE(address) ((void)(address))
#else
#define SGRL_FORCE_INLINE inline
#define SGRL_LAMBDA_FORCE_INLINE
#define SGRL_RESTRICT
#define SGRL_PREFETCH_READ(address) ((void)(address))
#define SGRL_PREFETCH_WRITE(address) ((void)(address))
#endif

namespace sgrl::detail {

/// Standard 128-bit unsigned integer as two halves: just the operations sgrl's heaps use
/// (order, equality, bitwise and, xor, not), with the same results as a native one.
struct UInt128Pair {
  std::uint64_t high = 0;
  std::uint64_t low = 0;
  friend constexpr bool operator<(UInt128Pair a, UInt128Pair b) {
    return a.high != b.high ? a.high < b.high : a.low < b.low;
  }
  friend constexpr bool operator<=(UInt128Pair a, UInt128Pair b) { return !(b < a); }
  friend constexpr bool operator==(UInt128Pair a, UInt128Pair b) { return a.high == b.high && a.low == b.low; }
  friend constexpr bool operator!=(UInt128Pair a, UInt128Pair b) { return !(a == b); }
  friend constexpr UInt128Pair operator^(UInt128Pair a, UInt128Pair b) { return {a.high ^ b.high, a.low ^ b.low}; }
  friend constexpr UInt128Pair operator&(UInt128Pair a, UInt128Pair b) { return {a.high & b.high, a.low & b.low}; }
  friend constexpr UInt128Pair operator~(UInt128Pair a) { return {~a.high, ~a.low}; }
};
constexpr UInt128Pair makeUInt128Pair(std::uint64_t high, std::uint64_t low) { return {high, low}; }
constexpr std::uint64_t low64(UInt128Pair value) { return value.low; }
/// All ones when yes (0 or 1) is 1, else zero.
constexpr UInt128Pair maskOf(UInt128Pair, std::uint64_t yes) { return {0 - yes, 0 - yes}; }

#if !defined(SGRL_NO_EXTENSIONS) && defined(__SIZEOF_INT128__)
__extension__ typedef unsigned __int128 UInt128;
constexpr UInt128 makeUInt128(std::uint64_t high, std::uint64_t low) {
  return (static_cast<UInt128>(high) << 64) | low;
}
constexpr std::uint64_t low64(UInt128 value) { return static_cast<std::uint64_t>(value); }
constexpr UInt128 maskOf(UInt128, std::uint64_t yes) { return UInt128{0} - yes; }
#else
using UInt128 = UInt128Pair;
constexpr UInt128 makeUInt128(std::uint64_t high, std::uint64_t low) { return makeUInt128Pair(high, low); }
#endif

}  // namespace sgrl::detail
