/**
 * @file   DeformationGradient.h
 * @brief  Per-triangle deformation gradients against a rest pose (Sumner & Popović 2004), their
 *         polar decomposition, and the rotation / stretch measures the pose features use.
 *
 * For a triangle (v1, v2, v3) Sumner & Popović add a fourth vertex v4 = v1 + n / sqrt(|n|),
 * n = (v2 - v1) x (v3 - v1), form V = [v2 - v1, v3 - v1, v4 - v1] in the rest pose and V' in the
 * pose, and define the deformation gradient Q = V' V^-1 (3 by 3, it maps the rest triangle's edges
 * and its scaled normal onto the pose's).
 *
 * Fast exact polar decomposition. With right-handed orthonormal frames B = [t1 t2 n^] of the rest
 * triangle and B' of the pose triangle (t1 along the first edge, n^ the unit normal),
 * V = B diag(U, sqrt|n|) with U the 2 by 2 upper-triangular in-plane coordinates of the two edges,
 * so Q = B' diag(M, s) B^T with M = U' U^-1 and s = sqrt(det M) = sqrt(|n'| / |n|) > 0.
 * det M > 0 always (both frames follow the vertex order), so det Q > 0: the deformation gradient
 * of a non-degenerate triangle is never a reflection. The 2 by 2 polar decomposition M = R2 S2 is
 * closed form (R2 is the rotation by atan2(m21 - m12, m11 + m22)), hence
 *   R = B' diag(R2, 1) B^T,   S = B diag(S2, s) B^T,
 * which by uniqueness of the polar decomposition of a nonsingular matrix IS the polar
 * decomposition of Q. No iteration and no SVD per triangle; the rest frames are computed once per
 * mesh (DeformationGradientRest). PolarDecomposition() is the general SVD-based routine for any
 * 3 by 3 matrix (used by the tests to check the fast path, and for callers with other matrices).
 *
 * Measures: the rotation angle of R in [0, pi], its axis-angle vector (angle times unit axis),
 * and the stretch ||S - I||_F (0 for a rigid motion of the triangle).
 */
#ifndef animseg_DeformationGradient_h
#define animseg_DeformationGradient_h

#include "animseg/Status.h"
#include "animseg/Types.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <vector>

namespace animseg
{
/**
 * Polar decomposition Q = R S of a 3 by 3 matrix with R a proper rotation (det R = +1) and S
 * symmetric, from Eigen's JacobiSVD Q = U Sigma W^T: R = U D W^T, S = W D Sigma W^T with
 * D = diag(1, 1, det(U W^T)). For det Q > 0 this is the usual polar decomposition (S positive
 * definite); for a reflection (det Q < 0) the smallest singular direction is flipped, so R is the
 * rotation closest to Q and S has one negative eigenvalue.
 * @param[in]  Q  3 by 3 matrix
 * @param[out] R  3 by 3 rotation
 * @param[out] S  3 by 3 symmetric matrix
 */
void PolarDecomposition(const Eigen::Matrix3d& Q, Eigen::Matrix3d& R, Eigen::Matrix3d& S);

/**
 * True when the triangle whose edges from its first corner are `e1` and `e2` has zero area:
 * |e1 x e2| <= 1e-12 (its longest edge)^2. That holds for coincident or collinear corners (up
 * to double rounding) and depends on the triangle alone, not on the mesh's extent: a vertex far
 * from the others does not make the small triangles elsewhere "zero area". Non-finite edges count
 * as zero area.
 */
inline bool HasZeroArea(const Eigen::Vector3d& e1, const Eigen::Vector3d& e2)
{
  const double longest2 =
    std::max({ e1.squaredNorm(), e2.squaredNorm(), (e2 - e1).squaredNorm() });
  return !(e1.cross(e2).norm() > 1e-12 * longest2);
}

/// Rotation angle of a rotation matrix, in [0, pi]: atan2(|vee(R - R^T)| / 2, (tr R - 1) / 2),
/// evaluated with std::atan in half-angle form; accurate near 0 and near pi (unlike acos of the
/// trace).
double RotationAngle(const Eigen::Matrix3d& R);

/// Axis-angle vector of a rotation matrix: angle in [0, pi] times the unit axis (the zero vector
/// for the identity). At exactly pi the sign of the axis is arbitrary (but deterministic).
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R);

/**
 * The rest-pose part of the deformation gradients, computed once per mesh and reused for every
 * pose (thread-safe to share: all members are read-only after Build).
 */
class DeformationGradientRest
{
public:
  /**
   * @param[in] rest       #V by 3 rest-pose coordinates
   * @param[in] triangles  #F by 3 vertex indices in [0, #V)
   * @return an error naming the first zero-area rest triangle (HasZeroArea), an index out of
   *   range, or non-finite coordinates
   */
  Status Build(const Points& rest, const Triangles& triangles);

  int NumberOfVertices() const { return this->VertexCount; }
  int NumberOfTriangles() const { return static_cast<int>(this->Faces.rows()); }
  const Triangles& GetTriangles() const { return this->Faces; }
  const Points& GetRest() const { return this->RestPoints; }
  /// #F rest-pose triangle areas.
  const Eigen::VectorXd& GetTriangleAreas() const { return this->Areas; }

  /**
   * Deformation gradient Q = V' V^-1 of triangle `f` in `pose` (#V by 3). A zero-area pose
   * triangle gives a singular Q with the pose normal taken as 0 (Sumner's v4 = v1 then).
   */
  Eigen::Matrix3d Gradient(const Points& pose, int f) const;

  /**
   * Polar factors of the deformation gradient of triangle `f` in `pose`, by the closed form of
   * the file description. When the pose triangle has zero area the frame of the pose triangle is
   * completed arbitrarily (deterministically) and s = 0.
   * @param[out] R  rotation (det +1)
   * @param[out] stretch  ||S - I||_F
   */
  void Decompose(const Points& pose, int f, Eigen::Matrix3d& R, double& stretch) const;

  /// Same, returning S as well (S = B diag(S2, s) B^T, symmetric positive definite).
  void Decompose(const Points& pose, int f, Eigen::Matrix3d& R, Eigen::Matrix3d& S) const;

  /// Where RotationMeasures writes, per triangle from the first one measured (null: not wanted).
  struct MeasureOutput
  {
    double* Vector = nullptr;  ///< 3 per triangle: RotationVector(R)
    double* Angle = nullptr;   ///< 1 per triangle: RotationAngle(R)
    double* Stretch = nullptr; ///< 1 per triangle: ||S - I||_F
  };

  /**
   * The rotation vector, angle and stretch of triangles [first, last) of `pose`: the values of
   * Decompose followed by RotationVector / RotationAngle, equal to them to rounding. The
   * triangles are taken a batch at a time, so that the arithmetic of a batch runs in SIMD lanes
   * and its square roots and divisions overlap (the per-triangle functions wait on each in
   * turn); the rare triangles the batch formula does not cover (a degenerate pose triangle, or
   * a rotation above 120 degrees, where the axis comes from the quaternion) go through the
   * per-triangle functions.
   */
  void RotationMeasures(const Points& pose, int first, int last, const MeasureOutput& out) const;

private:
  /// Triangles per batch of RotationMeasures.
  static constexpr int MeasureBatch = 64;
  /// The columns of RestFrames.
  enum FrameColumn
  {
    Basis = 0,         ///< 9 columns: t1, t2, n^ of the rest triangle (its frame B, column-major)
    InvU00 = 9,        ///< U^-1, upper triangular
    InvU01 = 10,
    InvU11 = 11,
    InvTwiceArea = 12, ///< 1 / |n| of the rest triangle
    FrameColumns = 13
  };
  Eigen::Matrix3d RestBasis(int f) const;
  void PosePlanar(const Points& pose, int f, Eigen::Matrix3d& poseBasis, double M[4],
    double& s) const;
  template <bool WithStretch>
  void MeasureTriangles(const Points& pose, int first, int last, const MeasureOutput& out) const;

  int VertexCount = 0;
  Triangles Faces;
  Points RestPoints;
  Eigen::VectorXd Areas;
  /// #F + MeasureBatch (a padding batch) by FrameColumns, one quantity per column: contiguous
  /// over the triangles, so that the batches of RotationMeasures read them straight into SIMD
  /// lanes.
  Eigen::Matrix<double, Eigen::Dynamic, FrameColumns> RestFrames;
};
} // namespace animseg

#endif
