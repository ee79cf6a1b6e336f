/**
 * Helpers of the motion-merge and boundary-refinement tests: an articulated tube with exactly
 * rigid parts, partition comparison, per-segment connectivity, an independent error evaluation.
 */
#ifndef animseg_MotionMergeTestUtilities_h
#define animseg_MotionMergeTestUtilities_h

#include "animseg/AffineFit.h"
#include "animseg/MeshTopology.h"
#include "animseg/Types.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace animseg_test
{
/// An open tube along x, `parts` rigid parts of `ringsPerPart` rings each (ring resolution
/// `around`), bending at the joints about alternating axes over `frames` frames. Vertex
/// (ring i, position j) is i * around + j. Optionally a second tube, disjoint, offset in y.
struct ArticulatedTube
{
  animseg::Points Rest;
  animseg::PoseList Frames;
  animseg::Triangles Faces;
  animseg::Labels Parts;
};

inline ArticulatedTube MakeArticulatedTube(
  int parts, int ringsPerPart, int around, int frames, double noise = 0.0, bool twoTubes = false)
{
  ArticulatedTube tube;
  const int rings = parts * ringsPerPart;
  const int perTube = rings * around;
  const int tubes = twoTubes ? 2 : 1;
  const int n = perTube * tubes;
  const double spacing = 1.0 / ringsPerPart, radius = 0.3;
  tube.Rest.resize(n, 3);
  tube.Parts.resize(n);
  std::vector<int> faces;
  for (int k = 0; k < tubes; ++k)
  {
    for (int i = 0; i < rings; ++i)
    {
      for (int j = 0; j < around; ++j)
      {
        const double a = 2.0 * M_PI * j / around;
        const int v = k * perTube + i * around + j;
        tube.Rest.row(v) << (i + 0.5) * spacing, radius * std::cos(a) + 3.0 * k,
          radius * std::sin(a);
        tube.Parts[v] = k * parts + i / ringsPerPart;
      }
    }
    for (int i = 0; i + 1 < rings; ++i)
    {
      for (int j = 0; j < around; ++j)
      {
        const int a = k * perTube + i * around + j;
        const int b = k * perTube + i * around + (j + 1) % around;
        const int c = a + around, d = b + around;
        faces.insert(faces.end(), { a, b, d, a, d, c });
      }
    }
  }
  tube.Faces = Eigen::Map<animseg::Triangles>(faces.data(), faces.size() / 3, 3);
  unsigned state = 12345u;
  auto uniform = [&state]() {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / double(1u << 24) - 0.5;
  };
  tube.Frames.assign(frames, animseg::Points(n, 3));
  for (int f = 0; f < frames; ++f)
  {
    for (int k = 0; k < tubes; ++k)
    {
      // Transform of each part: parent's transform times a rotation about the joint.
      std::vector<Eigen::Isometry3d> pose(parts);
      Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
      root.translate(Eigen::Vector3d(0.1 * f, 0.05 * std::sin(f + k), 0.0));
      root.rotate(Eigen::AngleAxisd(0.2 * std::sin(0.3 * f + k), Eigen::Vector3d::UnitY()));
      pose[0] = root;
      for (int p = 1; p < parts; ++p)
      {
        const Eigen::Vector3d joint(p * 1.0, 3.0 * k, 0.0);
        const Eigen::Vector3d axis = (p % 2) ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
        const double angle = 0.7 * std::sin(2.0 * M_PI * f / frames * (1.0 + 0.37 * p) + p + k);
        Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
        local.translate(joint);
        local.rotate(Eigen::AngleAxisd(angle, axis));
        local.translate(-joint);
        pose[p] = pose[p - 1] * local;
      }
      for (int v = k * perTube; v < (k + 1) * perTube; ++v)
      {
        const Eigen::Vector3d x = tube.Rest.row(v).transpose();
        Eigen::Vector3d y = pose[tube.Parts[v] - k * parts] * x;
        for (int c = 0; c < 3; ++c)
        {
          y[c] += noise * uniform();
        }
        tube.Frames[f].row(v) = y.transpose();
      }
    }
  }
  return tube;
}

/// True when the two labelings are the same partition (equal up to renaming).
inline bool SamePartition(const animseg::Labels& a, const animseg::Labels& b)
{
  if (a.size() != b.size())
  {
    return false;
  }
  std::map<int, int> ab, ba;
  for (Eigen::Index v = 0; v < a.size(); ++v)
  {
    auto i = ab.emplace(a[v], b[v]);
    auto j = ba.emplace(b[v], a[v]);
    if (i.first->second != b[v] || j.first->second != a[v])
    {
      return false;
    }
  }
  return true;
}

/// Fraction of vertices whose label agrees with `truth` under the best one-to-one-free mapping
/// (each label of `a` to its majority true label).
inline double MajorityAgreement(const animseg::Labels& a, const animseg::Labels& truth)
{
  std::map<int, std::map<int, int>> counts;
  for (Eigen::Index v = 0; v < a.size(); ++v)
  {
    ++counts[a[v]][truth[v]];
  }
  int agree = 0;
  for (const auto& c : counts)
  {
    int best = 0;
    for (const auto& t : c.second)
    {
      best = std::max(best, t.second);
    }
    agree += best;
  }
  return double(agree) / a.size();
}

/// Number of distinct labels.
inline int CountLabels(const animseg::Labels& labels)
{
  return static_cast<int>(std::set<int>(labels.data(), labels.data() + labels.size()).size());
}

/// Number of labels whose vertices do not form one connected piece.
inline int CountDisconnected(const animseg::Labels& labels, const animseg::Triangles& faces)
{
  const animseg::VertexAdjacency adjacency =
    animseg::BuildVertexAdjacency(static_cast<int>(labels.size()), faces);
  animseg::Labels components;
  const int count = animseg::ConnectedComponents(
    adjacency, [&labels](int u, int v) { return labels[u] == labels[v]; }, components);
  return count - CountLabels(labels);
}

/// Σ_v of the residual of v under its segment's least-squares transforms, computed directly
/// (per-vertex residuals under Solve()d transforms), independent of the refinement's bookkeeping.
inline double DirectSegmentationError(
  const animseg::Points& rest, const animseg::PoseList& frames, const animseg::Labels& labels)
{
  const int segments = labels.maxCoeff() + 1;
  std::vector<animseg::AffineFitStatistics> stats(segments, animseg::AffineFitStatistics(
                                                              static_cast<int>(frames.size())));
  for (Eigen::Index v = 0; v < labels.size(); ++v)
  {
    stats[labels[v]].AddVertex(static_cast<int>(v), rest, frames);
  }
  std::vector<animseg::AffineTransforms> transforms(segments);
  for (int s = 0; s < segments; ++s)
  {
    stats[s].Solve(transforms[s]);
  }
  double total = 0.0;
  for (Eigen::Index v = 0; v < labels.size(); ++v)
  {
    total += animseg::VertexResidual(static_cast<int>(v), rest, frames, transforms[labels[v]]);
  }
  return total;
}

/// Units of `ringsPerUnit` consecutive rings of each tube of `ringsPerTube` rings of `around`
/// vertices (each unit connected; ids ascend along x, tube by tube).
inline animseg::Labels RingUnits(
  const ArticulatedTube& tube, int around, int ringsPerUnit, int ringsPerTube)
{
  const int unitsPerTube = (ringsPerTube + ringsPerUnit - 1) / ringsPerUnit;
  animseg::Labels units(tube.Rest.rows());
  for (Eigen::Index v = 0; v < units.size(); ++v)
  {
    const int ring = static_cast<int>(v) / around;
    units[v] = ring / ringsPerTube * unitsPerTube + ring % ringsPerTube / ringsPerUnit;
  }
  return units;
}

/// The affine-fit statistics of each unit (ids 0..max).
inline std::vector<animseg::AffineFitStatistics> UnitStatistics(
  const ArticulatedTube& tube, const animseg::Labels& units)
{
  std::vector<animseg::AffineFitStatistics> statistics;
  EXPECT_TRUE(animseg::AffineFitStatistics::ComputeSegments(
    tube.Rest, tube.Frames, units, units.maxCoeff() + 1, statistics, 1));
  return statistics;
}

/// The vertex labels of a grouping of units: groupOf[unit] per vertex.
inline animseg::Labels Grouped(const animseg::Labels& units, const std::vector<int>& groupOf)
{
  animseg::Labels grouped(units.size());
  for (Eigen::Index v = 0; v < units.size(); ++v)
  {
    grouped[v] = groupOf[units[v]];
  }
  return grouped;
}

/// Scale-free E_RMS (Kavan et al. 2010 ×2/d) of a total squared error over n vertices, k frames.
inline double ScaleFreeERMS(double totalSquaredError, int n, int k, double diagonal)
{
  return 1000.0 * std::sqrt(totalSquaredError / (3.0 * n * k)) * 2.0 / diagonal;
}
} // namespace animseg_test

#endif
