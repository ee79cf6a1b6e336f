/**
 * @file   PolynomialTrig.h
 * @brief  Arctangent, sine and cosine on the ranges that the SIMD batches need, as polynomials
 *         without calls, so that a loop over them vectorises (its conditions become selects: the
 *         kernels are built without floating-point traps, CMakeLists.txt). Internal header.
 */
#ifndef animseg_PolynomialTrig_h
#define animseg_PolynomialTrig_h

namespace animseg
{
/// atan(sine / onePlusCosine) for sine >= 0 and onePlusCosine > 0 with a ratio of at most
/// tan(3 pi / 8): half the angle atan2(sine, cosine) below 135 degrees (the half-angle form
/// tan(a / 2) = sin a / (1 + cos a), which also holds for a sine and a cosine scaled alike);
/// within 5e-16 relative of std::atan. Above tan(pi/8) the argument is reduced by
/// atan(z) = pi/4 + atan((z - 1) / (z + 1)) (one division either way); on |u| <= tan(pi/8),
/// atan(u) = u + u t Q(t), t = u^2, with Q of degree 10 interpolating (atan(sqrt t)/sqrt t - 1)/t
/// at the Chebyshev nodes of [0, tan^2(pi/8)] (computed in 50-digit arithmetic).
inline double HalfAngleArctangent(double sine, double onePlusCosine)
{
  constexpr double tanPiOver8 = 0.41421356237309503;
  const bool reduced = sine > tanPiOver8 * onePlusCosine;
  const double u = reduced ? (sine - onePlusCosine) / (sine + onePlusCosine) : sine / onePlusCosine;
  const double t = u * u;
  // Horner, written out: a loop over the coefficients would keep the caller's loop scalar.
  const double q = -0.3333333333333312 +
    t * (0.19999999999940893 +
      t * (-0.14285714279250245 +
        t * (0.11111110744919658 +
          t * (-0.09090896809064027 +
            t * (0.07692045330902225 +
              t * (-0.06662951813629191 +
                t * (0.05846878297330872 +
                  t * (-0.05035102456601552 +
                    t * (0.03796525745386593 + t * -0.017805397205419446)))))))));
  const double arctangent = u + (u * t) * q;
  return reduced ? 0.78539816339744831 + arctangent : arctangent;
}

/// sin x and cos x for |x| <= pi/3, within 3e-16 relative of std::sin and std::cos: their Taylor
/// polynomials to degrees 17 and 18, whose remainders there are below 3e-17.
inline void SineAndCosine(double x, double& sine, double& cosine)
{
  const double t = x * x;
  // Horner in t, from the highest coefficient down (1 / 17! and 1 / 18!).
  double s = 1.0 / 355687428096000.0;
  s = s * t - 1.0 / 1307674368000.0;
  s = s * t + 1.0 / 6227020800.0;
  s = s * t - 1.0 / 39916800.0;
  s = s * t + 1.0 / 362880.0;
  s = s * t - 1.0 / 5040.0;
  s = s * t + 1.0 / 120.0;
  s = s * t - 1.0 / 6.0;
  sine = x + (x * t) * s;
  double c = -1.0 / 6402373705728000.0;
  c = c * t + 1.0 / 20922789888000.0;
  c = c * t - 1.0 / 87178291200.0;
  c = c * t + 1.0 / 479001600.0;
  c = c * t - 1.0 / 3628800.0;
  c = c * t + 1.0 / 40320.0;
  c = c * t - 1.0 / 720.0;
  c = c * t + 1.0 / 24.0;
  c = c * t - 0.5;
  cosine = 1.0 + t * c;
}
} // namespace animseg

#endif
