// Built as C++17 (test_headers_cxx17) and as C++20 (test_headers_cxx20) from every public
// header of the runtime, without linking it: only inline code runs. Checks that the
// translation unit really is of the standard asked for, that sgrl::Span converts from
// what the headers' callers pass (and to and from std::span in C++20), and that the
// hand-written == and != of the value types compare member by member.
#include "sgrl_all_headers.h"

#include <array>
#include <cstdio>
#include <type_traits>
#include <vector>
#if SGRL_SPAN_HAS_STD_SPAN
#include <iterator>
#endif

#if defined(_MSVC_LANG)
#define SGRL_TEST_CPLUSPLUS _MSVC_LANG
#else
#define SGRL_TEST_CPLUSPLUS __cplusplus
#endif
#if SGRL_EXPECTED_CXX_STANDARD == 17
static_assert(SGRL_TEST_CPLUSPLUS == 201703L, "test_headers_cxx17 must compile as C++17");
#elif SGRL_EXPECTED_CXX_STANDARD == 20
static_assert(SGRL_TEST_CPLUSPLUS == 202002L, "test_headers_cxx20 must compile as C++20");
#endif

namespace {

int failures = 0;

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "FAILED: %s\n", what);
    ++failures;
  }
}

double sum(sgrl::Span<const double> values) {
  double s = 0.0;
  for (double v : values) s += v;
  return s;
}

void fill(sgrl::Span<double> out, double value) {
  for (double& v : out) v = value;
}

// Compile-time checks of what converts to a Span.
static_assert(std::is_convertible<std::vector<double>&, sgrl::Span<const double>>::value, "");
static_assert(std::is_convertible<const std::vector<double>&, sgrl::Span<const double>>::value, "");
static_assert(!std::is_convertible<const std::vector<double>&, sgrl::Span<double>>::value, "");
static_assert(std::is_convertible<std::array<int, 3>&, sgrl::Span<int>>::value, "");
static_assert(!std::is_convertible<const std::array<int, 3>&, sgrl::Span<int>>::value, "");
static_assert(std::is_convertible<sgrl::Span<double>, sgrl::Span<const double>>::value, "");
static_assert(!std::is_convertible<sgrl::Span<const double>, sgrl::Span<double>>::value, "");
static_assert(!std::is_convertible<std::vector<float>&, sgrl::Span<const double>>::value, "");
static_assert(!std::is_convertible<std::vector<double>&, sgrl::Span<const float>>::value, "");

constexpr sgrl::Vec2 kA{1.0, 2.0};
static_assert(kA == sgrl::Vec2{1.0, 2.0} && kA != sgrl::Vec2{1.0, 3.0}, "constexpr Vec2 ==");
static_assert(sgrl::Cell{1, 2} != sgrl::Cell{2, 1}, "constexpr Cell !=");
static_assert(sgrl::wheelSpeeds(sgrl::Action::Left) == sgrl::WheelSpeeds{0.5, 0.0}, "constexpr WheelSpeeds ==");

void checkSpan() {
  std::vector<double> v{1.0, 2.0, 3.0, 4.0};
  const std::vector<double>& cv = v;
  std::array<double, 2> a{5.0, 6.0};
  double c[3] = {7.0, 8.0, 9.0};
  check(sum(v) == 10.0 && sum(cv) == 10.0 && sum(a) == 11.0 && sum(c) == 24.0, "Span from containers");
  check(sum({v.data() + 1, 2}) == 5.0, "Span from a pointer and a count");
  const sgrl::Span<const double> s(v);
  check(s.size() == 4 && !s.empty() && s.data() == v.data() && s.front() == 1.0 && s.back() == 4.0, "Span members");
  check(s[2] == 3.0 && s.end() - s.begin() == 4, "Span access");
  check(s.subspan(1, 2).size() == 2 && s.subspan(1, 2)[0] == 2.0 && s.subspan(3).size() == 1, "Span subspan");
  check(s.first(2).back() == 2.0 && s.last(1).front() == 4.0, "Span first / last");
  check(sgrl::Span<const double>().empty() && sgrl::Span<const double>().data() == nullptr, "empty Span");
  fill(v, 0.5);
  fill(a, 0.25);
  fill(sgrl::Span<double>(c).subspan(1), 2.0);
  check(v[3] == 0.5 && a[1] == 0.25 && c[0] == 7.0 && c[2] == 2.0, "writes through Span<double>");
  const sgrl::Span<double> writable(v);
  check(sum(writable) == 2.0, "Span<double> -> Span<const double>");
#if SGRL_SPAN_HAS_STD_SPAN
  // C++20 callers keep passing and receiving std::span.
  const std::span<const double> fromStd(v);
  check(sum(fromStd) == 2.0, "std::span -> Span");
  const std::span<const double> toStd = s;
  const std::span<double> toStdWritable = writable;
  std::span<const double> assigned;
  assigned = s;
  check(toStd.size() == 4 && toStdWritable.data() == v.data() && assigned.size() == 4, "Span -> std::span");
  check(std::ranges::distance(s) == 4 && sum(std::span<double>(writable)) == 2.0, "Span is a contiguous range");
  const std::span<double> fromRvalue = sgrl::Span<double>(v);
  check(fromRvalue.size() == 4, "Span<double> rvalue -> std::span<double>");
#endif
}

void checkOperators() {
  check(sgrl::Vec2{1.0, 2.0} == sgrl::Vec2{1.0, 2.0} && sgrl::Vec2{1.0, 2.0} != sgrl::Vec2{2.0, 1.0}, "Vec2");
  check(sgrl::Color{1, 2, 3, 4} == sgrl::Color{1, 2, 3, 4} && sgrl::Color{1, 2, 3, 4} != sgrl::Color{1, 2, 3, 5},
        "Color");
  check(sgrl::BodyId{1, 2} == sgrl::BodyId{1, 2} && sgrl::BodyId{1, 2} != sgrl::BodyId{1, 3}, "BodyId");
  check(sgrl::RobotPose{1.0, 2.0, 3.0} != sgrl::RobotPose{1.0, 2.0, 0.0}, "RobotPose");
  const sgrl::InputNormalisation n{"a", 2.0, 0.0, 1.0};
  check(n == sgrl::InputNormalisation{"a", 2.0, 0.0, 1.0}, "InputNormalisation ==");
  check(n != sgrl::InputNormalisation{"b", 2.0, 0.0, 1.0}, "InputNormalisation compares the name");
  check(n != sgrl::InputNormalisation{"a", 2.0, 0.0, 2.0}, "InputNormalisation compares the range");
  sgrl::BasisSpec p, q;
  p.inputs.push_back(n);
  check(p != q, "BasisSpec compares the inputs");
  q.inputs.push_back(n);
  check(p == q, "BasisSpec ==");
  check(sgrl::NavTextField{"k", "1"} != sgrl::NavTextField{"k", "2"}, "NavTextField");
  check(sgrl::Grid() == sgrl::Grid(), "Grid ==");
  check(sgrl::SaSettings{}.behindThreshold == 3.141592653589793238462643383279502884 / 2.0, "pi / 2");
}

}  // namespace

int main() {
  checkSpan();
  checkOperators();
  if (failures == 0) std::printf("headers: C++%d, all checks passed\n", SGRL_EXPECTED_CXX_STANDARD);
  return failures == 0 ? 0 : 1;
}
