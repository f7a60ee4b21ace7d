// Deterministic sin, cos, atan2 and hypot from + - * / and sqrt only (portable_math.h).
//
// sin and cos: Cody-Waite reduction by multiples of pi/2 with pi/2 split in three parts
// (each product n * part is exact for |n| < 2^20), then the minimax polynomials of
// fdlibm's __kernel_sin / __kernel_cos on [-pi/4, pi/4] (Sun Microsystems' published
// coefficients), evaluated in their order so the rounding stays below one ulp.
// atan2: the quadrant from the signs, t = min/max in [0, 1], a reduction to 0 <= u < 1/4
// from the quarter below t (see atanUnit), and the Taylor series of atan to u^31.
#include "sgrl/portable_math.h"

#include <algorithm>
#include <cmath>

namespace sgrl {
namespace {

constexpr double kPi = 3.14159265358979311600e+00;
constexpr double kHalfPi = 1.57079632679489655800e+00;
constexpr double kTwoOverPi = 6.36619772367581382433e-01;
constexpr double kPiLow = 1.2246467991473532e-16;     // pi - kPi
constexpr double kHalfPiLow = 6.123233995736766e-17;  // pi/2 - kHalfPi
// pi/2 = kHalfPi1 + kHalfPi2 + kHalfPi3 (+ far smaller): the first two have 33 bits.
constexpr double kHalfPi1 = 1.57079632673412561417e+00;
constexpr double kHalfPi2 = 6.07710050630396597660e-11;
constexpr double kHalfPi3 = 2.02226624879595063154e-21;
constexpr double kReductionLimit = 1048576.0 * kHalfPi;  // |n| < 2^20

/// sin(x) + (the correction y): |x| <= pi/4, y the reduction's tail.
double kernelSin(double x, double y) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03, S3 = -1.98412698298579493134e-04,
                   S4 = 2.75573137070700676789e-06, S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double z = x * x;
  const double v = z * x;
  const double r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  return x - ((z * (0.5 * y - v * r) - y) - v * S1);
}

double kernelCos(double x, double y) {
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03, C3 = 2.48015872894767294178e-05,
                   C4 = -2.75573143513906633035e-07, C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double z = x * x;
  const double r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  const double halfZ = 0.5 * z;
  const double w = 1.0 - halfZ;
  return w + (((1.0 - w) - halfZ) + (z * r - x * y));
}

/// x = n * pi/2 + (head + tail), |head + tail| <= about pi/4; returns n mod 4.
int reduce(double x, double& head, double& tail) {
  if (std::abs(x) <= 0.785398163397448279) {
    head = x, tail = 0.0;
    return 0;
  }
  double n = x * kTwoOverPi;
  n = n >= 0.0 ? std::floor(n + 0.5) : -std::floor(-n + 0.5);  // round half away; no FE mode dependence
  if (std::abs(x) >= kReductionLimit) {
    // Beyond exact products: still only + - * /, so still deterministic (documented).
    const double r = ((x - n * kHalfPi1) - n * kHalfPi2) - n * kHalfPi3;
    head = r, tail = 0.0;
  } else {
    const double r1 = x - n * kHalfPi1;  // exact
    const double w = n * kHalfPi2;
    const double r2 = r1 - w;
    const double wTail = ((r1 - r2) - w);  // what r2 lost
    const double r3 = r2 - n * kHalfPi3;
    head = r3;
    tail = (r2 - r3) - n * kHalfPi3 + wTail;
  }
  const double quarter = n - 4.0 * std::floor(n / 4.0);
  return static_cast<int>(quarter);
}

/// atan(t) for t in [0, 1]: atan(c) + atan(u), u = (t - c) / (1 + t c) in [0, 1/4), with c
/// the quarter at or below t (t - c is exact, and u >= 0 so nothing cancels), and atan(c)
/// in two parts (hi + lo) so that its rounding does not add to the result's.
double atanUnit(double t) {
  static constexpr double kAtanHi[5] = {0.0, 0.24497866312686414, 0.4636476090008061, 0.6435011087932844,
                                        0.7853981633974483};
  static constexpr double kAtanLo[5] = {0.0, 1.0698755618734451e-17, 2.2698777452961687e-17, 1.5834785051444286e-17,
                                        3.061616997868383e-17};
  const int quarter = static_cast<int>(std::floor(t * 4.0));  // 0..4
  const double c = 0.25 * quarter;
  const double u = quarter == 0 ? t : (t - c) / (1.0 + t * c);
  // Taylor: u - u^3/3 + ... + u^29/29 - u^31/31; the rest is below 1e-19 u for u < 1/4.
  static constexpr double kTerms[15] = {-1.0 / 3,  1.0 / 5,   -1.0 / 7,  1.0 / 9,   -1.0 / 11,
                                        1.0 / 13,  -1.0 / 15, 1.0 / 17,  -1.0 / 19, 1.0 / 21,
                                        -1.0 / 23, 1.0 / 25,  -1.0 / 27, 1.0 / 29,  -1.0 / 31};
  const double z = u * u;
  double sum = 0.0;
  for (int k = 14; k >= 0; --k) sum = z * (kTerms[k] + sum);
  return kAtanHi[quarter] + ((u * sum + kAtanLo[quarter]) + u);
}

}  // namespace

double portableSin(double radians) {
  if (!std::isfinite(radians)) return std::sin(radians);
  double head = 0.0, tail = 0.0;
  switch (reduce(radians, head, tail)) {
    case 0: return kernelSin(head, tail);
    case 1: return kernelCos(head, tail);
    case 2: return -kernelSin(head, tail);
    default: return -kernelCos(head, tail);
  }
}

double portableCos(double radians) {
  if (!std::isfinite(radians)) return std::cos(radians);
  double head = 0.0, tail = 0.0;
  switch (reduce(radians, head, tail)) {
    case 0: return kernelCos(head, tail);
    case 1: return -kernelSin(head, tail);
    case 2: return -kernelCos(head, tail);
    default: return kernelSin(head, tail);
  }
}

double portableAtan2(double y, double x) {
  if (!std::isfinite(x) || !std::isfinite(y)) return std::atan2(y, x);
  if (x == 0.0 && y == 0.0) return std::signbit(x) ? std::copysign(kPi, y) : y;
  const double ax = std::abs(x), ay = std::abs(y);
  // One step from a in [0, pi/4] to the octant, with pi/2 and pi in two parts as atan(c) above.
  const bool negativeX = std::signbit(x);
  double angle = 0.0;
  if (ay <= ax) {
    const double a = atanUnit(ay / ax);
    angle = negativeX ? (kPi - a) + kPiLow : a;
  } else {
    const double a = atanUnit(ax / ay);
    angle = negativeX ? (kHalfPi + a) + kHalfPiLow : (kHalfPi - a) + kHalfPiLow;
  }
  return std::copysign(angle, y);
}

double portableHypot(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return std::hypot(x, y);
  const double largest = std::max(std::abs(x), std::abs(y));
  // Powers of two scale exactly.
  if (largest > 1e150) return 0x1p600 * std::sqrt((x * 0x1p-600) * (x * 0x1p-600) + (y * 0x1p-600) * (y * 0x1p-600));
  if (largest < 1e-150 && largest > 0.0)
    return 0x1p-600 * std::sqrt((x * 0x1p600) * (x * 0x1p600) + (y * 0x1p600) * (y * 0x1p600));
  return std::sqrt(x * x + y * y);
}

}  // namespace sgrl
