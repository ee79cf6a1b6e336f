#include "animseg/DeformationGradient.h"

#include "AnimationChecks.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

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
  double diagonal2 = 0.0;
  if (n > 0)
  {
    diagonal2 = (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).squaredNorm();
  }
  const double tolerance = 1e-14 * diagonal2;

  this->VertexCount = n;
  this->Faces = triangles;
  this->RestPoints = rest;
  this->Areas.resize(triangles.rows());
  this->Frames.resize(static_cast<size_t>(triangles.rows()));
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const Eigen::Vector3d p1 = rest.row(triangles(f, 0));
    const Eigen::Vector3d e1 = Eigen::Vector3d(rest.row(triangles(f, 1))) - p1;
    const Eigen::Vector3d e2 = Eigen::Vector3d(rest.row(triangles(f, 2))) - p1;
    const Eigen::Vector3d normal = e1.cross(e2);
    const double length = e1.norm();
    const double twiceArea = normal.norm();
    if (!(0.5 * twiceArea > tolerance) || length == 0.0)
    {
      std::ostringstream msg;
      msg << "rest pose: triangle " << f << " (vertices " << triangles(f, 0) << ", "
          << triangles(f, 1) << ", " << triangles(f, 2)
          << ") has zero area, its deformation gradient is undefined";
      this->Frames.clear();
      this->VertexCount = 0;
      return Status::Error(msg.str());
    }
    Frame& frame = this->Frames[static_cast<size_t>(f)];
    const Eigen::Vector3d t1 = e1 / length;
    const Eigen::Vector3d nn = normal / twiceArea;
    const Eigen::Vector3d t2 = nn.cross(t1);
    frame.Basis.col(0) = t1;
    frame.Basis.col(1) = t2;
    frame.Basis.col(2) = nn;
    // U = [[|e1|, e2.t1], [0, e2.t2]], e2.t2 = |n| / |e1|.
    const double u00 = length;
    const double u01 = e2.dot(t1);
    const double u11 = twiceArea / length;
    frame.InvU00 = 1.0 / u00;
    frame.InvU01 = -u01 / (u00 * u11);
    frame.InvU11 = 1.0 / u11;
    frame.InvTwiceArea = 1.0 / twiceArea;
    this->Areas[f] = 0.5 * twiceArea;
  }
  return Status::Ok();
}

//------------------------------------------------------------------------------
void DeformationGradientRest::PosePlanar(
  const Points& pose, int f, Eigen::Matrix3d& poseBasis, double M[4], double& s) const
{
  const Frame& frame = this->Frames[static_cast<size_t>(f)];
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
  M[0] = v00 * frame.InvU00;
  M[1] = v00 * frame.InvU01 + v01 * frame.InvU11;
  M[2] = v10 * frame.InvU00;
  M[3] = v10 * frame.InvU01 + v11 * frame.InvU11;
  s = std::sqrt(twiceArea * frame.InvTwiceArea);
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
  return poseBasis * D * this->Frames[static_cast<size_t>(f)].Basis.transpose();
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
  const Eigen::Matrix3d& A = this->Frames[static_cast<size_t>(f)].Basis;
  double S2[3];
  PolarRotation(A, B, M, R, S2);
  const double d0 = S2[0] - 1.0, d1 = S2[2] - 1.0, d2 = s - 1.0;
  stretch = std::sqrt(d0 * d0 + d1 * d1 + 2.0 * S2[1] * S2[1] + d2 * d2);
}

//------------------------------------------------------------------------------
void DeformationGradientRest::Decompose(
  const Points& pose, int f, Eigen::Matrix3d& R, Eigen::Matrix3d& S) const
{
  Eigen::Matrix3d B;
  double M[4];
  double s;
  this->PosePlanar(pose, f, B, M, s);
  const Eigen::Matrix3d& A = this->Frames[static_cast<size_t>(f)].Basis;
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
