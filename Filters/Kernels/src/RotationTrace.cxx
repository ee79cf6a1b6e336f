#include "RotationTrace.h"

#include "AvxCopy.h"
#include "PolynomialTrig.h"

#include <algorithm>
#include <cmath>

namespace animseg
{
ANIMSEG_AVX_COPY void MaxRotationTraces(RotationTraceBatch& batch, int count)
{
  // The two largest singular values are the square roots of the eigenvalues of M = HᵀH, found
  // by the steps of Eigen's SelfAdjointEigenSolver::computeDirect: M shifted by its mean
  // eigenvalue and scaled into [−1, 1], then the trigonometric solution of its characteristic
  // cubic. The library's atan2, cos and sin are replaced by polynomials (PolynomialTrig.h), so
  // that one loop without calls or branches handles every lane. Measured per matrix: 24 ns with
  // AVX and 51 ns without, against 91 ns for Eigen's computeDirect with the library's functions.
  const double* h[9];
  for (int k = 0; k < 9; ++k)
  {
    h[k] = batch.H[k];
  }
  double* trace = batch.Trace;
  constexpr double third = 1.0 / 3.0;
  constexpr double sqrt3 = 1.7320508075688772;
  constexpr double pi = 3.141592653589793;
  for (int i = 0; i < count; ++i)
  {
    const double h00 = h[0][i], h01 = h[1][i], h02 = h[2][i];
    const double h10 = h[3][i], h11 = h[4][i], h12 = h[5][i];
    const double h20 = h[6][i], h21 = h[7][i], h22 = h[8][i];
    // The lower triangle of M.
    const double m00 = h00 * h00 + h10 * h10 + h20 * h20;
    const double m10 = h01 * h00 + h11 * h10 + h21 * h20;
    const double m20 = h02 * h00 + h12 * h10 + h22 * h20;
    const double m11 = h01 * h01 + h11 * h11 + h21 * h21;
    const double m21 = h02 * h01 + h12 * h11 + h22 * h21;
    const double m22 = h02 * h02 + h12 * h12 + h22 * h22;
    const double shift = (m00 + m11 + m22) / 3.0;
    double a00 = m00 - shift, a11 = m11 - shift, a22 = m22 - shift;
    double a10 = m10, a20 = m20, a21 = m21;
    const double scale = std::max(std::max(std::max(std::abs(a00), std::abs(a11)),
                                    std::max(std::abs(a22), std::abs(a10))),
      std::max(std::abs(a20), std::abs(a21)));
    const double divisor = scale > 0.0 ? scale : 1.0; // M = shift I: the scaled matrix is 0
    a00 /= divisor;
    a11 /= divisor;
    a22 /= divisor;
    a10 /= divisor;
    a20 /= divisor;
    a21 /= divisor;
    // The characteristic equation x³ − c2 x² + c1 x − c0 = 0.
    const double c0 = a00 * a11 * a22 + 2.0 * a10 * a20 * a21 - a00 * a21 * a21 -
      a11 * a20 * a20 - a22 * a10 * a10;
    const double c1 = a00 * a11 - a10 * a10 + a00 * a22 - a20 * a20 + a11 * a22 - a21 * a21;
    const double c2 = a00 + a11 + a22;
    const double c2Over3 = c2 * third;
    const double aOver3 = std::max((c2 * c2Over3 - c1) * third, 0.0);
    const double halfB = 0.5 * (c0 + c2Over3 * (2.0 * c2Over3 * c2Over3 - c1));
    const double q = std::max(aOver3 * aOver3 * aOver3 - halfB * halfB, 0.0);
    const double rho = std::sqrt(aOver3);
    // θ = atan2(√q, halfB) / 3 ∈ [0, π/3]: atan2(y, x) = 2 atan(y / (r + x)) for x >= 0 and
    // π − 2 atan(y / (r − x)) for x < 0, r = √(x² + y²) (no cancellation either way).
    const double sineLike = std::sqrt(q);
    const double onePlusCosineLike = std::sqrt(q + halfB * halfB) + std::abs(halfB);
    const double half =
      HalfAngleArctangent(sineLike, onePlusCosineLike > 0.0 ? onePlusCosineLike : 1.0);
    const double angle = halfB >= 0.0 ? 2.0 * half : pi - 2.0 * half;
    double sine, cosine;
    SineAndCosine(angle * third, sine, cosine);
    // The roots in ascending order (cos decreases on [0, π]), scaled and shifted back.
    const double l0 = (c2Over3 - rho * (cosine + sqrt3 * sine)) * scale + shift;
    const double l1 = (c2Over3 - rho * (cosine - sqrt3 * sine)) * scale + shift;
    const double l2 = (c2Over3 + 2.0 * rho * cosine) * scale + shift;
    const double s1 = std::sqrt(std::max(0.0, l1));
    const double s2 = std::sqrt(std::max(0.0, l2));
    const double determinant = h00 * (h11 * h22 - h12 * h21) - h01 * (h10 * h22 - h12 * h20) +
      h02 * (h10 * h21 - h11 * h20);
    // The smallest singular value as |det H| / (s1 s2) rather than √l0: l0 carries an error of
    // about ε l2, so √l0 is wrong by up to √ε s2 when H is (nearly) of rank 2, as the moments of
    // a planar segment are (every segment of three vertices); the determinant is exactly 0 there.
    // At most s1, as the smallest must be.
    const double product = s1 * s2;
    const double s0 =
      product > 0.0 ? std::min(s1, std::abs(determinant) / product) : std::sqrt(std::max(0.0, l0));
    trace[i] = s2 + s1 + (determinant < 0.0 ? -s0 : s0);
  }
}
} // namespace animseg
