/**
 * Small generated articulated meshes with known answers, shared by the feature and clustering
 * kernel tests (TestDeformationGradient, TestPoseFeatures, TestPoseClustering).
 */
#ifndef animseg_ArticulatedTestMeshes_h
#define animseg_ArticulatedTestMeshes_h

#include "animseg/MeshTopology.h"
#include "animseg/Types.h"

#include "KernelTestUtilities.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <vector>

namespace animseg_test
{
/// A grid (MakeGrid) with a deterministic bumpy height so that no two triangles are coplanar.
inline void MakeBumpyGrid(int nx, int ny, animseg::Points& points, animseg::Triangles& triangles)
{
  MakeGrid(nx, ny, points, triangles);
  for (Eigen::Index v = 0; v < points.rows(); ++v)
  {
    points(v, 2) = 0.3 * std::sin(0.7 * points(v, 0) + 0.3) * std::cos(0.5 * points(v, 1) + 0.1);
  }
}

/// Applies a rigid motion x -> R x + t to every point.
inline animseg::Points RigidlyMoved(
  const animseg::Points& points, const Eigen::Matrix3d& R, const Eigen::Vector3d& t)
{
  animseg::Points moved(points.rows(), 3);
  for (Eigen::Index v = 0; v < points.rows(); ++v)
  {
    moved.row(v) = (R * Eigen::Vector3d(points.row(v)) + t).transpose();
  }
  return moved;
}

/**
 * Folds a flat grid strip (z = 0, x along the strip) at the vertical lines x = joints[k]: the
 * vertices with original x > joints[k] rotate by angles[k] about the current position of that
 * line (axis along y), joints applied in order. Triangles between two joints move rigidly with
 * their part, so part p (between joints p-1 and p) has rotation angle |angles[0] + ... +
 * angles[p-1]| about y. `part` gets the part of each vertex, -1 for a vertex on a joint line.
 */
inline animseg::Points FoldStrip(const animseg::Points& flat, const std::vector<double>& joints,
  const std::vector<double>& angles, animseg::Labels* part = nullptr)
{
  animseg::Points pose = flat;
  for (size_t k = 0; k < joints.size(); ++k)
  {
    // Current position of the joint line: the image of (joints[k], *, 0); take the first vertex
    // found on it.
    Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
    for (Eigen::Index v = 0; v < flat.rows(); ++v)
    {
      if (flat(v, 0) == joints[k])
      {
        pivot = pose.row(v).transpose();
        break;
      }
    }
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angles[k], Eigen::Vector3d::UnitY()).toRotationMatrix();
    for (Eigen::Index v = 0; v < flat.rows(); ++v)
    {
      if (flat(v, 0) > joints[k])
      {
        Eigen::Vector3d p = pose.row(v).transpose() - pivot;
        p.y() = 0.0;
        const double y = pose(v, 1);
        Eigen::Vector3d q = R * p + pivot;
        q.y() = y;
        pose.row(v) = q.transpose();
      }
    }
  }
  if (part)
  {
    part->resize(flat.rows());
    for (Eigen::Index v = 0; v < flat.rows(); ++v)
    {
      int p = 0;
      bool onJoint = false;
      for (const double j : joints)
      {
        onJoint = onJoint || flat(v, 0) == j;
        p += flat(v, 0) > j ? 1 : 0;
      }
      (*part)[v] = onJoint ? -1 : p;
    }
  }
  return pose;
}

/// Two disjoint copies of a grid side by side (two connected components).
inline void MakeTwoGrids(int nx, int ny, animseg::Points& points, animseg::Triangles& triangles)
{
  animseg::Points p;
  animseg::Triangles t;
  MakeBumpyGrid(nx, ny, p, t);
  points.resize(2 * p.rows(), 3);
  points.topRows(p.rows()) = p;
  points.bottomRows(p.rows()) = p;
  points.bottomRows(p.rows()).col(0).array() += nx + 5.0;
  triangles.resize(2 * t.rows(), 3);
  triangles.topRows(t.rows()) = t;
  triangles.bottomRows(t.rows()) = t.array() + static_cast<int>(p.rows());
}

/// True when every label value 0..max forms one connected set of vertices; `count` = #labels.
inline bool AllClustersConnected(const animseg::VertexAdjacency& adjacency,
  const animseg::Labels& labels, int& count, std::string* why = nullptr)
{
  count = labels.size() ? labels.maxCoeff() + 1 : 0;
  std::vector<int> sizes(static_cast<size_t>(count), 0);
  for (Eigen::Index v = 0; v < labels.size(); ++v)
  {
    if (labels[v] < 0 || labels[v] >= count)
    {
      return false;
    }
    ++sizes[labels[v]];
  }
  for (int c = 0; c < count; ++c)
  {
    if (sizes[c] == 0)
    {
      if (why)
      {
        *why = "cluster id " + std::to_string(c) + " is empty";
      }
      return false;
    }
  }
  animseg::Labels pieces;
  const int pieceCount = animseg::ConnectedComponents(
    adjacency, [&](int u, int v) { return labels[u] == labels[v]; }, pieces);
  if (pieceCount != count && why)
  {
    *why = std::to_string(count) + " clusters form " + std::to_string(pieceCount) +
      " connected pieces";
  }
  return pieceCount == count;
}
} // namespace animseg_test

#endif
