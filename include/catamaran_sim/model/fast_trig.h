/// \file fast_trig.h
/// \brief sin and cos of many angles at once, in a form the compiler vectorises (branch-free,
/// no library call): the environment's harmonic sums spend most of their time here.
///
/// Method: x = q pi/2 + r with q the nearest integer to 2x/pi and r reduced in three parts
/// (Cody & Waite 1980, "Software Manual for the Elementary Functions"; pi/2 = P1 + P2 + P3
/// with P1, P2 of 30 significant bits, so q P1 and q P2 are exact for |q| < 2^23, i.e.
/// |x| < 1.3e7 rad), then the Taylor series of sin r to r^17 and cos r to r^18 on
/// |r| <= pi/4 (truncation below 1e-19) and the quadrant q mod 4. Measured against std::sin
/// and std::cos: test_environment_fields.FastSinCosMatchesTheLibrary.
#pragma once


namespace catamaran_sim {
namespace model {

/// \brief Round to the nearest integer (ties to even) for |y| < 2^51, without a branch.
inline double roundNearest(double y) {
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  return (y + kRound) - kRound;
}

inline void sinCos(double x, double* sin_x, double* cos_x) {
  constexpr double kTwoOverPi = 0.6366197723675814;
  constexpr double kP1 = 1.5707963276654482, kP2 = -8.705515692000731e-10,
                   kP3 = -3.50343439808993e-19;
  const double q = roundNearest(x * kTwoOverPi);
  const double r = ((x - q * kP1) - q * kP2) - q * kP3;
  const double z = r * r;
  // 1/n! with alternating signs.
  const double s = r + r * z * (-1.0 / 6 + z * (1.0 / 120 + z * (-1.0 / 5040 + z * (1.0 / 362880 +
                   z * (-1.0 / 39916800 + z * (1.0 / 6227020800 + z * (-1.0 / 1307674368000 +
                   z * (1.0 / 355687428096000))))))));
  const double c = 1.0 + z * (-0.5 + z * (1.0 / 24 + z * (-1.0 / 720 + z * (1.0 / 40320 +
                   z * (-1.0 / 3628800 + z * (1.0 / 479001600 + z * (-1.0 / 87178291200 +
                   z * (1.0 / 20922789888000 + z * (-1.0 / 6402373705728000)))))))));
  // The quadrant Q = q mod 4 in {0, 1, 2, 3}, and from it, all in arithmetic (no branch, so
  // loops of it vectorise): odd Q swaps sin and cos; sin < 0 for Q = 2, 3; cos < 0 for 1, 2.
  const double quadrant = q - 4.0 * roundNearest(0.25 * q - 0.375);
  const double half = roundNearest(0.5 * quadrant - 0.25);          // 0, 0, 1, 1
  const double odd = quadrant - 2.0 * half;                         // 0, 1, 0, 1
  const double h = roundNearest(0.5 * (quadrant + 1.0) - 0.25);     // 0, 1, 1, 2
  const double cos_negative = h * (2.0 - h);                        // 0, 1, 1, 0
  *sin_x = (1.0 - 2.0 * half) * (s + odd * (c - s));
  *cos_x = (1.0 - 2.0 * cos_negative) * (c + odd * (s - c));
}

/// \brief sin and cos of x[i], i < n, into s and c.
void sinCosArray(const double* x, double* s, double* c, int n);

/// \brief For i = 0 .. n-1 in order: body(i, sin x_i, cos x_i) with x_i = angle(i), the sines
/// and cosines taken 64 at a time by sinCosArray. Callers sum in `body` in index order, so a
/// result does not depend on the vector width the CPU offers.
template <class Angle, class Body>
void forEachSinCos(int n, Angle angle, Body body) {
  constexpr int kChunk = 64;
  double x[kChunk], s[kChunk], c[kChunk];
  for (int start = 0; start < n; start += kChunk) {
    const int m = n - start < kChunk ? n - start : kChunk;
    for (int i = 0; i < m; ++i) x[i] = angle(start + i);
    sinCosArray(x, s, c, m);
    for (int i = 0; i < m; ++i) body(start + i, s[i], c[i]);
  }
}

}  // namespace model
}  // namespace catamaran_sim
