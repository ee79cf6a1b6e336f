#include "animseg/DeformationGradient.h"

#include "AnimationChecks.h"
#include "AvxCopy.h"
#include "PolynomialTrig.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace animseg
{
//------------------------------------------------------------------------------
void PolarDecomposition(const Eigen::Matrix3d& Q, Eigen::Matrix3d& R, Eigen::Matrix3d& S)
{
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(Q, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d& U = svd.matrixU();
  const Eigen::Matrix3d& W = svd.matrixV();
  Eigen::Vector3d sigma = svd.singularValues();
  Eigen::Vector3d d(1.0, 1.0, (U * W.transpose()).determinant() < 0.0 ? -1.0 : 1.0);
  R = U * d.asDiagonal() * W.transpose();
  S = W * (d.cwiseProduct(sigma)).asDiagonal() * W.transpose();
  S = 0.5 * (S + S.transpose()).eval();
}

//------------------------------------------------------------------------------
double RotationAngle(const Eigen::Matrix3d& R)
{
  // sin = |vee(R - R^T)| / 2 and cos = (tr R - 1) / 2; atan2 of the pair is accurate near 0
  // (sin ~ angle) and near pi (cos ~ -1), unlike acos of the trace.
  const double x = R(2, 1) - R(1, 2);
  const double y = R(0, 2) - R(2, 0);
  const double z = R(1, 0) - R(0, 1);
  const double sine = 0.5 * std::sqrt(x * x + y * y + z * z);
  const double cosine = 0.5 * (R(0, 0) + R(1, 1) + R(2, 2) - 1.0);
  // atan2(sine, cosine) through std::atan, which is much cheaper than std::atan2 here: the
  // half-angle form tan(a/2) = sin / (1 + cos) below 120 degrees, pi - atan(sin / -cos) above
  // (both accurate: no cancellation in either branch).
  if (cosine > -0.5)
  {
    return 2.0 * std::atan(sine / (1.0 + cosine));
  }
  return M_PI - std::atan(sine / -cosine);
}

//------------------------------------------------------------------------------
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R)
{
  const double cosine = 0.5 * (R(0, 0) + R(1, 1) + R(2, 2) - 1.0);
  if (cosine > -0.5)
  {
    // Angle below 120 degrees: the skew part gives the axis accurately.
    const Eigen::Vector3d vee(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
    const double sine = 0.5 * vee.norm();
    if (sine == 0.0)
    {
      return Eigen::Vector3d::Zero();
    }
    const double angle = 2.0 * std::atan(sine / (1.0 + cosine)); // atan2(sine, cosine)
    return vee * (0.5 * angle / sine);
  }
  // Large angles: through the quaternion (robust near pi).
  Eigen::Quaterniond q(R);
  if (q.w() < 0.0)
  {
    q.coeffs() = -q.coeffs();
  }
  const double sn = q.vec().norm();
  if (sn == 0.0)
  {
    return Eigen::Vector3d::Zero();
  }
  const double angle = 2.0 * std::atan2(sn, q.w());
  return q.vec() * (angle / sn);
}

//------------------------------------------------------------------------------
Status DeformationGradientRest::Build(const Points& rest, const Triangles& triangles)
{
  const int n = static_cast<int>(rest.rows());
  for (int v = 0; v < n; ++v)
  {
    if (!rest.row(v).allFinite())
    {
      std::ostringstream msg;
      msg << "rest pose: vertex " << v << " has a non-finite coordinate";
      return Status::Error(msg.str());
    }
  }
  const Status indices = CheckTriangleIndices(triangles, n);
  if (!indices)
  {
    return indices;
  }
  this->VertexCount = n;
  this->Faces = triangles;
  this->RestPoints = rest;
  this->Areas.resize(triangles.rows());
  // One batch of RotationMeasures more, with the frames of a unit right triangle: a batch that
  // starts at any triangle reads defined values in its lanes past the last one.
  const Eigen::Index padded = triangles.rows() + MeasureBatch;
  this->RestFrames.setZero(padded, FrameColumns);
  const int unitFrame[] = { Basis + 0, Basis + 4, Basis + 8, InvU00, InvU11, InvTwiceArea };
  for (Eigen::Index f = triangles.rows(); f < padded; ++f)
  {
    for (const int column : unitFrame)
    {
      this->RestFrames(f, column) = 1.0;
    }
  }
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const Eigen::Vector3d p1 = rest.row(triangles(f, 0));
    const Eigen::Vector3d e1 = Eigen::Vector3d(rest.row(triangles(f, 1))) - p1;
    const Eigen::Vector3d e2 = Eigen::Vector3d(rest.row(triangles(f, 2))) - p1;
    const Eigen::Vector3d normal = e1.cross(e2);
    const double length = e1.norm();
    const double twiceArea = normal.norm();
    if (HasZeroArea(e1, e2))
    {
      std::ostringstream msg;
      msg << "rest pose: triangle " << f << " (vertices " << triangles(f, 0) << ", "
          << triangles(f, 1) << ", " << triangles(f, 2)
          << ") has zero area, its deformation gradient is undefined";
      this->RestFrames.resize(0, FrameColumns);
      this->VertexCount = 0;
      return Status::Error(msg.str());
    }
    const Eigen::Vector3d t1 = e1 / length;
    const Eigen::Vector3d nn = normal / twiceArea;
    const Eigen::Vector3d t2 = nn.cross(t1);
    for (int c = 0; c < 3; ++c)
    {
      this->RestFrames(f, Basis + c) = t1[c];
      this->RestFrames(f, Basis + 3 + c) = t2[c];
      this->RestFrames(f, Basis + 6 + c) = nn[c];
    }
    // U = [[|e1|, e2.t1], [0, e2.t2]], e2.t2 = |n| / |e1|.
    const double u00 = length;
    const double u01 = e2.dot(t1);
    const double u11 = twiceArea / length;
    this->RestFrames(f, InvU00) = 1.0 / u00;
    this->RestFrames(f, InvU01) = -u01 / (u00 * u11);
    this->RestFrames(f, InvU11) = 1.0 / u11;
    this->RestFrames(f, InvTwiceArea) = 1.0 / twiceArea;
    this->Areas[f] = 0.5 * twiceArea;
  }
  return Status::Ok();
}

//------------------------------------------------------------------------------
Eigen::Matrix3d DeformationGradientRest::RestBasis(int f) const
{
  Eigen::Matrix3d basis;
  for (int k = 0; k < 9; ++k)
  {
    basis.data()[k] = this->RestFrames(f, Basis + k);
  }
  return basis;
}

//------------------------------------------------------------------------------
void DeformationGradientRest::PosePlanar(
  const Points& pose, int f, Eigen::Matrix3d& poseBasis, double M[4], double& s) const
{
  const int i0 = this->Faces(f, 0), i1 = this->Faces(f, 1), i2 = this->Faces(f, 2);
  const Eigen::Vector3d p1 = pose.row(i0);
  const Eigen::Vector3d e1 = Eigen::Vector3d(pose.row(i1)) - p1;
  const Eigen::Vector3d e2 = Eigen::Vector3d(pose.row(i2)) - p1;
  const Eigen::Vector3d normal = e1.cross(e2);
  const double length = e1.norm();
  const double twiceArea = normal.norm();
  Eigen::Vector3d t1, nn;
  if (length > 0.0)
  {
    t1 = e1 / length;
  }
  else
  {
    const double l2 = e2.norm();
    t1 = l2 > 0.0 ? Eigen::Vector3d(e2 / l2) : Eigen::Vector3d::UnitX();
  }
  if (twiceArea > 0.0)
  {
    nn = normal / twiceArea;
  }
  else
  {
    nn = t1.unitOrthogonal();
  }
  const Eigen::Vector3d t2 = nn.cross(t1);
  poseBasis.col(0) = t1;
  poseBasis.col(1) = t2;
  poseBasis.col(2) = nn;
  // U' (full 2 by 2: its lower-left entry is 0 unless the triangle is degenerate), M = U' U^-1.
  const double v00 = e1.dot(t1), v01 = e2.dot(t1);
  const double v10 = e1.dot(t2), v11 = e2.dot(t2);
  const auto frame = this->RestFrames.row(f);
  M[0] = v00 * frame[InvU00];
  M[1] = v00 * frame[InvU01] + v01 * frame[InvU11];
  M[2] = v10 * frame[InvU00];
  M[3] = v10 * frame[InvU01] + v11 * frame[InvU11];
  s = std::sqrt(twiceArea * frame[InvTwiceArea]);
}

//------------------------------------------------------------------------------
Eigen::Matrix3d DeformationGradientRest::Gradient(const Points& pose, int f) const
{
  Eigen::Matrix3d poseBasis;
  double M[4];
  double s;
  this->PosePlanar(pose, f, poseBasis, M, s);
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
  D(0, 0) = M[0];
  D(0, 1) = M[1];
  D(1, 0) = M[2];
  D(1, 1) = M[3];
  D(2, 2) = s;
  return poseBasis * D * this->RestBasis(f).transpose();
}

namespace
{
/// Closed-form polar decomposition of a 2 by 2 matrix with positive determinant.
inline void Polar2(const double M[4], double& c, double& sn, double S2[3])
{
  const double x = M[0] + M[3];
  const double y = M[2] - M[1];
  const double r = std::sqrt(x * x + y * y); // entries are O(stretch): no overflow
  if (r > 0.0)
  {
    c = x / r;
    sn = y / r;
  }
  else
  {
    c = 1.0;
    sn = 0.0;
  }
  // S2 = R2^T M, symmetric (symmetrised against rounding).
  S2[0] = c * M[0] + sn * M[2];
  S2[1] = 0.5 * ((c * M[1] + sn * M[3]) + (-sn * M[0] + c * M[2]));
  S2[2] = -sn * M[1] + c * M[3];
}

/// The rotation part of a face's deformation: the polar decomposition (Polar2) of its in-plane
/// 2x2 map M, turned into the 3D rotation R taking the rest frame A to the pose frame B (third
/// columns: the normals); S2 is the symmetric in-plane stretch.
inline void PolarRotation(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B, const double M[4],
  Eigen::Matrix3d& R, double S2[3])
{
  double c, sn;
  Polar2(M, c, sn, S2);
  const Eigen::Vector3d r1 = c * B.col(0) + sn * B.col(1);
  const Eigen::Vector3d r2 = c * B.col(1) - sn * B.col(0);
  R.noalias() = r1 * A.col(0).transpose();
  R.noalias() += r2 * A.col(1).transpose();
  R.noalias() += B.col(2) * A.col(2).transpose();
}
} // namespace

//------------------------------------------------------------------------------
void DeformationGradientRest::Decompose(
  const Points& pose, int f, Eigen::Matrix3d& R, double& stretch) const
{
  Eigen::Matrix3d B;
  double M[4];
  double s;
  this->PosePlanar(pose, f, B, M, s);
  const Eigen::Matrix3d A = this->RestBasis(f);
  double S2[3];
  PolarRotation(A, B, M, R, S2);
  const double d0 = S2[0] - 1.0, d1 = S2[2] - 1.0, d2 = s - 1.0;
  stretch = std::sqrt(d0 * d0 + d1 * d1 + 2.0 * S2[1] * S2[1] + d2 * d2);
}

namespace
{
/// The values of one batch of MeasureTriangles in lanes (structure of arrays).
template <int Batch>
struct TriangleLanes
{
  // Initialised: the arithmetic runs over whole batches, the last one's unused lanes included.
  alignas(64) double E1[3][Batch] = {}, E2[3][Batch] = {}; ///< the edges p1 - p0, p2 - p0
  alignas(64) double Lengths[Batch], TwiceAreas[Batch], Cosines[Batch], HalfAngles[Batch];
  alignas(64) double Scales[Batch], Vees[3][Batch], Stretches[Batch];
};

/// The rest frames of a batch's triangles, one pointer per quantity (a column of RestFrames
/// from the batch's first row: its lanes).
struct RestFrameLanes
{
  const double* Basis[9]; ///< t1, t2, n^ of the rest triangle (column-major)
  const double* InvU00;
  const double* InvU01;
  const double* InvU11;
  const double* InvTwiceArea;
};

/// The edges of triangles [start, start + count) of `points` (row-major #V by 3) into the lanes.
template <int Batch>
ANIMSEG_INLINE_INTO_COPY void GatherEdges(const double* points, const Triangles& faces, int start,
  int count, TriangleLanes<Batch>& lanes)
{
  for (int i = 0; i < count; ++i)
  {
    const double* p0 = points + 3 * static_cast<size_t>(faces(start + i, 0));
    const double* p1 = points + 3 * static_cast<size_t>(faces(start + i, 1));
    const double* p2 = points + 3 * static_cast<size_t>(faces(start + i, 2));
    for (int c = 0; c < 3; ++c)
    {
      lanes.E1[c][i] = p1[c] - p0[c];
      lanes.E2[c][i] = p2[c] - p0[c];
    }
  }
}

/// The arithmetic of PosePlanar, Polar2, the trace and skew part of PolarRotation's R and the
/// angle over a whole batch: one loop without branches or calls, which the compiler vectorises.
/// (Without the stretch, two of the loop's square roots are skipped.)
template <bool WithStretch, int Batch>
ANIMSEG_INLINE_INTO_COPY void MeasureLanes(const RestFrameLanes& rest, TriangleLanes<Batch>& lanes)
{
  for (int i = 0; i < Batch; ++i) // the whole batch: a fixed trip count vectorises best
  {
    const double a0 = lanes.E1[0][i], a1 = lanes.E1[1][i], a2 = lanes.E1[2][i];
    const double b0 = lanes.E2[0][i], b1 = lanes.E2[1][i], b2 = lanes.E2[2][i];
    // Pose frame: t = e1 / |e1|, n = e1 x e2 / |e1 x e2|, u = n x t (one division for both
    // reciprocals).
    const double n0 = a1 * b2 - a2 * b1, n1 = a2 * b0 - a0 * b2, n2 = a0 * b1 - a1 * b0;
    const double length = std::sqrt(a0 * a0 + a1 * a1 + a2 * a2);
    const double twiceArea = std::sqrt(n0 * n0 + n1 * n1 + n2 * n2);
    const double inverseProduct = 1.0 / (length * twiceArea);
    const double invLength = twiceArea * inverseProduct;
    const double invTwiceArea = length * inverseProduct;
    const double t0 = a0 * invLength, t1 = a1 * invLength, t2 = a2 * invLength;
    const double m0 = n0 * invTwiceArea, m1 = n1 * invTwiceArea, m2 = n2 * invTwiceArea;
    const double u0 = m1 * t2 - m2 * t1, u1 = m2 * t0 - m0 * t2, u2 = m0 * t1 - m1 * t0;
    // The in-plane map M = U' U^-1 and its polar rotation (c, s) and stretch (Polar2).
    const double v00 = a0 * t0 + a1 * t1 + a2 * t2, v01 = b0 * t0 + b1 * t1 + b2 * t2;
    const double v10 = a0 * u0 + a1 * u1 + a2 * u2, v11 = b0 * u0 + b1 * u1 + b2 * u2;
    const double i00 = rest.InvU00[i], i01 = rest.InvU01[i];
    const double i11 = rest.InvU11[i];
    const double M0 = v00 * i00, M1 = v00 * i01 + v01 * i11;
    const double M2 = v10 * i00, M3 = v10 * i01 + v11 * i11;
    const double x = M0 + M3, y = M2 - M1;
    const double invR = 1.0 / std::sqrt(x * x + y * y);
    const double c = x * invR, sn = y * invR;
    if (WithStretch)
    {
      const double S0 = c * M0 + sn * M2;
      const double S1 = 0.5 * ((c * M1 + sn * M3) + (-sn * M0 + c * M2));
      const double S2 = -sn * M1 + c * M3;
      const double normalStretch = std::sqrt(twiceArea * rest.InvTwiceArea[i]);
      const double d0 = S0 - 1.0, d1 = S2 - 1.0, d2 = normalStretch - 1.0;
      lanes.Stretches[i] = std::sqrt(d0 * d0 + d1 * d1 + 2.0 * S1 * S1 + d2 * d2);
    }
    // R = r A0^T + q A1^T + n A2^T (PolarRotation), with A the rest frame; only its trace
    // and skew part are needed: R(j, k) = r_j A_k0 + q_j A_k1 + n_j A_k2.
    const double r[3] = { c * t0 + sn * u0, c * t1 + sn * u1, c * t2 + sn * u2 };
    const double q[3] = { c * u0 - sn * t0, c * u1 - sn * t1, c * u2 - sn * t2 };
    const double n[3] = { m0, m1, m2 };
    auto R = [&](int j, int k) {
      return r[j] * rest.Basis[k][i] + q[j] * rest.Basis[3 + k][i] + n[j] * rest.Basis[6 + k][i];
    };
    const double cosine = 0.5 * (R(0, 0) + R(1, 1) + R(2, 2) - 1.0);
    const double w0 = R(2, 1) - R(1, 2);
    const double w1 = R(0, 2) - R(2, 0);
    const double w2 = R(1, 0) - R(0, 1);
    lanes.Vees[0][i] = w0;
    lanes.Vees[1][i] = w1;
    lanes.Vees[2][i] = w2;
    // The angle atan2(sine, cosine) = 2 atan(sine / (1 + cosine)), as RotationAngle and
    // RotationVector take it, and the vector's scale angle / (2 sine) (0 at the identity).
    // Lanes of a large angle or a degenerate triangle compute values that are not used.
    const double sine = 0.5 * std::sqrt(w0 * w0 + w1 * w1 + w2 * w2);
    const double halfAngle = HalfAngleArctangent(sine, 1.0 + cosine);
    lanes.Cosines[i] = cosine;
    lanes.HalfAngles[i] = halfAngle;
    lanes.Scales[i] = sine > 0.0 ? halfAngle / sine : 0.0;
    lanes.Lengths[i] = length;
    lanes.TwiceAreas[i] = twiceArea;
  }
}

/// The measures of triangles [start, start + count) from the lanes, written at their offsets
/// from `first`; the few triangles the lanes do not cover go through the per-triangle functions.
template <bool WithStretch, int Batch>
ANIMSEG_INLINE_INTO_COPY void WriteMeasures(const DeformationGradientRest& gradients,
  const Points& pose, int first, int start, int count, const TriangleLanes<Batch>& lanes,
  const DeformationGradientRest::MeasureOutput& out)
{
  for (int i = 0; i < count; ++i)
  {
    const int f = start + i;
    const size_t at = static_cast<size_t>(f - first);
    if (!(lanes.Lengths[i] > 0.0 && lanes.TwiceAreas[i] > 0.0 && lanes.Cosines[i] > -0.5))
    {
      // A degenerate pose triangle (its frame is completed otherwise) or a large angle.
      Eigen::Matrix3d R;
      double stretch;
      gradients.Decompose(pose, f, R, stretch);
      if (out.Vector)
      {
        Eigen::Map<Eigen::Vector3d>(out.Vector + 3 * at) = RotationVector(R);
      }
      if (out.Angle)
      {
        out.Angle[at] = RotationAngle(R);
      }
      if (WithStretch)
      {
        out.Stretch[at] = stretch;
      }
      continue;
    }
    if (out.Vector)
    {
      out.Vector[3 * at + 0] = lanes.Vees[0][i] * lanes.Scales[i];
      out.Vector[3 * at + 1] = lanes.Vees[1][i] * lanes.Scales[i];
      out.Vector[3 * at + 2] = lanes.Vees[2][i] * lanes.Scales[i];
    }
    if (out.Angle)
    {
      out.Angle[at] = 2.0 * lanes.HalfAngles[i];
    }
    if (WithStretch)
    {
      out.Stretch[at] = lanes.Stretches[i];
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
template <bool WithStretch>
ANIMSEG_INLINE_INTO_COPY void DeformationGradientRest::MeasureTriangles(
  const Points& pose, int first, int last, const MeasureOutput& out) const
{
  // A batch's values in lanes: the arithmetic of a batch runs in SIMD lanes (MeasureLanes), the
  // exceptions follow per triangle (WriteMeasures).
  TriangleLanes<MeasureBatch> lanes;
  const Eigen::Index rows = this->RestFrames.rows();
  for (int start = first; start < last; start += MeasureBatch)
  {
    const int count = std::min(MeasureBatch, last - start);
    GatherEdges(pose.data(), this->Faces, start, count, lanes);
    // Column k of RestFrames from row `start` (padded by a batch).
    const double* frames = this->RestFrames.data() + start;
    RestFrameLanes rest;
    for (int k = 0; k < 9; ++k)
    {
      rest.Basis[k] = frames + (Basis + k) * rows;
    }
    rest.InvU00 = frames + InvU00 * rows;
    rest.InvU01 = frames + InvU01 * rows;
    rest.InvU11 = frames + InvU11 * rows;
    rest.InvTwiceArea = frames + InvTwiceArea * rows;
    MeasureLanes<WithStretch>(rest, lanes);
    WriteMeasures<WithStretch>(*this, pose, first, start, count, lanes, out);
  }
}

//------------------------------------------------------------------------------
// Each copy of ANIMSEG_AVX_COPY has both MeasureTriangles inlined, vectorised for its width.
ANIMSEG_AVX_COPY void DeformationGradientRest::RotationMeasures(
  const Points& pose, int first, int last, const MeasureOutput& out) const
{
  if (out.Stretch)
  {
    this->MeasureTriangles<true>(pose, first, last, out);
  }
  else
  {
    this->MeasureTriangles<false>(pose, first, last, out);
  }
}

//------------------------------------------------------------------------------
void DeformationGradientRest::Decompose(
  const Points& pose, int f, Eigen::Matrix3d& R, Eigen::Matrix3d& S) const
{
  Eigen::Matrix3d B;
  double M[4];
  double s;
  this->PosePlanar(pose, f, B, M, s);
  const Eigen::Matrix3d A = this->RestBasis(f);
  double S2[3];
  PolarRotation(A, B, M, R, S2);
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
  D(0, 0) = S2[0];
  D(0, 1) = S2[1];
  D(1, 0) = S2[1];
  D(1, 1) = S2[2];
  D(2, 2) = s;
  S = A * D * A.transpose();
}
} // namespace animseg
