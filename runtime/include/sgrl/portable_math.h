#pragma once
// sin, cos, atan2 and hypot that give the same bits on every machine (docs/determinism.md).
//
// The C library picks its implementation of these functions by CPU when a program loads
// (glibc has FMA, AVX and SSE2 variants), and the variants round differently in the last
// bit for some inputs. sgrl's simulation and training call these instead. They are built
// from + - * / only, which IEEE 754 rounds the same everywhere, provided the compiler does
// not contract a * b + c into one fused multiply-add (every sgrl target builds with
// -ffp-contract=off; a host that compiles this file itself must do the same).
//
// Accuracy: within 2 units in the last place of the correctly rounded result for
// |x| <= 1e6 (sin, cos) and for every finite atan2 argument; tests/math checks it against
// the C library on millions of arguments. Larger |x| lose accuracy gradually in the
// argument reduction but stay deterministic. Non-finite arguments give what the C
// library gives (NaN for sin and cos of infinity; the IEEE special values of atan2).

namespace sgrl {

/// Sine of radians.
double portableSin(double radians);
/// Cosine of radians.
double portableCos(double radians);
/// Angle of the point (x, y) from +x, radians in [-pi, pi], as std::atan2(y, x).
double portableAtan2(double y, double x);
/// Length of (x, y): sqrt(x^2 + y^2) with IEEE's correctly rounded operations (within 1.25 ulp),
/// scaled by a power of two for |x|, |y| beyond 1e150 or below 1e-150 so that nothing
/// overflows or underflows. (The C library's hypot differs between library versions.)
double portableHypot(double x, double y);

}  // namespace sgrl
