#include "animseg/RigFit.h"

#include "AnimationChecks.h"
#include "SkinningEvaluation.h"
#include "animseg/Threads.h"

#include <Eigen/Dense>

#include <algorithm>
#include <string>
#include <utility>

namespace animseg
{
namespace
{
using Vector3 = Eigen::Vector3d;

/// The weighted-Kabsch statistics of the residual targets of bone b that involve another bone c
/// (RefitBones): sums over the vertices weighted by both, of w_b w_c [r; 1] and of
/// w_b w_c [r; 1] (r - centre_b)^T.
struct BonePair
{
  int Other = -1;
  Eigen::Vector4d Sum = Eigen::Vector4d::Zero();
  Eigen::Matrix<double, 4, 3> Moment = Eigen::Matrix<double, 4, 3>::Zero();
};

/// Refits every bone's rigid transform, frame by frame, given the weights (see RigFit.h).
/// The sums of the weighted Kabsch fit of bone b on its residual targets
/// q_v = a_v - sum_{c != b} w_vc T_c [r_v; 1] are split into a part of the frame's positions alone
/// (one pass over the bone's vertices) and parts linear in the other bones' transforms, whose
/// frame-independent coefficients (BonePair) are summed once: the Gauss-Seidel sweep over the
/// bones then costs nothing per vertex. Frames are independent, so the frame loop is parallel and
/// each frame's bone order is fixed.
void RefitBones(const Points& rest, const PoseList& frames, const SkinningWeights& weights,
  int numberOfBones, int threads, std::vector<Transform34>& bones)
{
  const int n = static_cast<int>(rest.rows());
  const int k = static_cast<int>(frames.size());
  const int influences = static_cast<int>(weights.Bones.cols());
  // The vertices of each bone (CSR, vertex order) with their weight.
  std::vector<int> offsets(numberOfBones + 1, 0);
  for (int v = 0; v < n; ++v)
  {
    for (int i = 0; i < influences && weights.Bones(v, i) >= 0; ++i)
    {
      ++offsets[weights.Bones(v, i) + 1];
    }
  }
  for (int b = 0; b < numberOfBones; ++b)
  {
    offsets[b + 1] += offsets[b];
  }
  std::vector<int> members(offsets.back());
  std::vector<double> memberWeight(offsets.back());
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (int v = 0; v < n; ++v)
  {
    for (int i = 0; i < influences && weights.Bones(v, i) >= 0; ++i)
    {
      const int slot = fill[weights.Bones(v, i)]++;
      members[slot] = v;
      memberWeight[slot] = weights.Weights(v, i);
    }
  }

  // Rest centroid of each bone's vertices (the reference point of the cross-covariances), the
  // frame-independent sums of the fit, each member's weighted offset from the centroid and the
  // bone's pairs. Bone by bone, in parallel: a bone's members are in vertex order, so its sums
  // are added in the order of a vertex-by-vertex pass.
  std::vector<Vector3> centres(numberOfBones, Vector3::Zero());
  std::vector<double> weightSquared(numberOfBones, 0.0);
  std::vector<Vector3> sumX(numberOfBones, Vector3::Zero());
  std::vector<Vector3> weightedOffset(offsets.back());
  std::vector<std::vector<BonePair>> pairs(numberOfBones);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int b = 0; b < numberOfBones; ++b)
  {
    for (int j = offsets[b]; j < offsets[b + 1]; ++j)
    {
      centres[b] += rest.row(members[j]).transpose();
    }
    centres[b] /= std::max(offsets[b + 1] - offsets[b], 1);
    std::vector<BonePair>& list = pairs[b];
    for (int j = offsets[b]; j < offsets[b + 1]; ++j)
    {
      const int v = members[j];
      const double w = memberWeight[j];
      const Eigen::Vector4d x(rest(v, 0), rest(v, 1), rest(v, 2), 1.0);
      const Vector3 d = x.head<3>() - centres[b];
      weightSquared[b] += w * w;
      sumX[b] += w * w * d;
      weightedOffset[j] = w * d;
      for (int l = 0; l < influences && weights.Bones(v, l) >= 0; ++l)
      {
        const int c = weights.Bones(v, l);
        if (c == b)
        {
          continue;
        }
        auto it =
          std::find_if(list.begin(), list.end(), [c](const BonePair& e) { return e.Other == c; });
        if (it == list.end())
        {
          it = list.emplace(list.end());
          it->Other = c;
        }
        const Eigen::Vector4d wx = (w * weights.Weights(v, l)) * x;
        it->Sum += wx;
        it->Moment += wx * d.transpose();
      }
    }
  }

#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int f = 0; f < k; ++f)
  {
    const Points& a = frames[f];
    for (int b = 0; b < numberOfBones; ++b)
    {
      const int begin = offsets[b], end = offsets[b + 1];
      const double c = weightSquared[b];
      if (begin == end || !(c > 0.0))
      {
        continue;
      }
      // min sum_v || w (R x + t) - q ||^2 = sum_v w^2 || R x + t - q / w ||^2: weighted Kabsch
      // with weights w^2 and targets q / w, with the rest coordinates taken relative to the
      // bone's rest centroid (no cancellation in the cross-covariance).
      // Scalar accumulators: Eigen's fixed-size sums were kept in memory in this loop.
      double y[3] = { 0.0, 0.0, 0.0 };
      double yx[3][3] = { { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 } };
      for (int j = begin; j < end; ++j)
      {
        const double* position = a.row(members[j]).data();
        const Vector3& offset = weightedOffset[j];
        for (int row = 0; row < 3; ++row)
        {
          y[row] += memberWeight[j] * position[row];
          for (int column = 0; column < 3; ++column)
          {
            yx[row][column] += position[row] * offset[column];
          }
        }
      }
      Vector3 sumY(y[0], y[1], y[2]);
      Eigen::Matrix3d sumYX;
      sumYX << yx[0][0], yx[0][1], yx[0][2], yx[1][0], yx[1][1], yx[1][2], yx[2][0], yx[2][1],
        yx[2][2];
      for (const BonePair& pair : pairs[b])
      {
        const Transform34& other = bones[static_cast<size_t>(pair.Other) * k + f];
        sumY -= other * pair.Sum;
        sumYX -= other * pair.Moment;
      }
      const Vector3 meanD = sumX[b] / c, meanY = sumY / c;
      const Eigen::Matrix3d cross = sumYX - c * meanY * meanD.transpose();
      const Vector3 meanX = centres[b] + meanD;
      Transform34& t = bones[static_cast<size_t>(b) * k + f];
      t.leftCols<3>() = KabschRotation(cross);
      t.col(3) = meanY - t.leftCols<3>() * meanX;
    }
  }
}

/// The mesh edges (u, v), u < v, whose ends are on different bones, each once, in increasing
/// order: the edges of UniqueEdges that the hierarchy uses, in the same order, without building
/// the whole mesh's adjacency.
std::vector<std::pair<int, int>> BoundaryEdges(const Triangles& triangles, const Labels& bones)
{
  std::vector<std::pair<int, int>> edges;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int u = triangles(t, c), v = triangles(t, (c + 1) % 3);
      if (bones[u] != bones[v])
      {
        edges.emplace_back(std::min(u, v), std::max(u, v));
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

/// Parents by a maximum spanning tree of the boundary lengths (see RigFit.h) and joints.
void BuildHierarchy(const Points& rest, const Triangles& triangles, const Labels& bones,
  int numberOfBones, int root, RigFitResult& result)
{
  const int n = static_cast<int>(rest.rows());
  const std::vector<std::pair<int, int>> edges = BoundaryEdges(triangles, bones);
  // Boundary length of each adjacent pair (a < b), accumulated in edge order.
  std::vector<std::vector<std::pair<int, double>>> boundary(numberOfBones);
  auto addLength = [&](int a, int b, double length) {
    auto& list = boundary[a];
    auto it = std::find_if(list.begin(), list.end(), [b](const auto& e) { return e.first == b; });
    if (it == list.end())
    {
      list.emplace_back(b, length);
    }
    else
    {
      it->second += length;
    }
  };
  for (const auto& [u, v] : edges)
  {
    const int a = bones[u], b = bones[v];
    const double length = (rest.row(u) - rest.row(v)).norm();
    addLength(a, b, length);
    addLength(b, a, length);
  }

  // Prim from the root; other pieces start at their largest bone and hang from the root.
  Eigen::VectorXi size = Eigen::VectorXi::Zero(numberOfBones);
  for (int v = 0; v < n; ++v)
  {
    ++size[bones[v]];
  }
  result.Parent.assign(numberOfBones, -1);
  std::vector<char> inTree(numberOfBones, 0);
  std::vector<double> best(numberOfBones, -1.0);
  std::vector<int> bestParent(numberOfBones, -1);
  std::vector<char> pieceTop(numberOfBones, 0);
  int start = root;
  for (int added = 0; added < numberOfBones; ++added)
  {
    int next = -1;
    for (int b = 0; b < numberOfBones; ++b)
    {
      if (!inTree[b] && bestParent[b] >= 0 && (next < 0 || best[b] > best[next]))
      {
        next = b;
      }
    }
    if (next < 0)
    {
      // A new piece (the first: the root's).
      if (added > 0)
      {
        start = -1;
        for (int b = 0; b < numberOfBones; ++b)
        {
          if (!inTree[b] && (start < 0 || size[b] > size[start]))
          {
            start = b;
          }
        }
        result.Parent[start] = root;
      }
      pieceTop[start] = 1;
      next = start;
    }
    else
    {
      result.Parent[next] = bestParent[next];
    }
    inTree[next] = 1;
    for (const auto& [neighbour, length] : boundary[next])
    {
      if (!inTree[neighbour] &&
        (length > best[neighbour] || (length == best[neighbour] && next < bestParent[neighbour])))
      {
        best[neighbour] = length;
        bestParent[neighbour] = next;
      }
    }
  }
  result.Root = root;

  // Joints: the centroid of the vertices on the edges shared with the parent (each vertex once).
  std::vector<std::pair<int, int>> jointVertices; // (bone, vertex)
  for (const auto& [u, v] : edges)
  {
    const int a = bones[u], b = bones[v];
    for (const int child : { a, b })
    {
      const int other = child == a ? b : a;
      if (result.Parent[child] == other && !pieceTop[child])
      {
        jointVertices.emplace_back(child, u);
        jointVertices.emplace_back(child, v);
      }
    }
  }
  std::sort(jointVertices.begin(), jointVertices.end());
  jointVertices.erase(std::unique(jointVertices.begin(), jointVertices.end()), jointVertices.end());
  result.Joints.setZero(numberOfBones, 3);
  std::vector<int> count(numberOfBones, 0);
  for (const auto& [bone, vertex] : jointVertices)
  {
    result.Joints.row(bone) += rest.row(vertex);
    ++count[bone];
  }
  for (int v = 0; v < n; ++v)
  {
    if (pieceTop[bones[v]])
    {
      result.Joints.row(bones[v]) += rest.row(v);
      ++count[bones[v]];
    }
  }
  for (int b = 0; b < numberOfBones; ++b)
  {
    result.Joints.row(b) /= static_cast<double>(std::max(count[b], 1));
  }
}
} // namespace

Status FitRig(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& segments, const RigFitOptions& options, RigFitResult& result)
{
  Status status = ValidateSkinningInput(rest, frames, segments);
  if (!status)
  {
    return status;
  }
  if (frames.size() < 2)
  {
    return Status::Error("a rig needs at least 2 frames, the animation has " +
      std::to_string(frames.size()));
  }
  if (options.MaxInfluences < 1 || options.MaxInfluences > 16)
  {
    return Status::Error("MaxInfluences must be in 1..16, got " +
      std::to_string(options.MaxInfluences));
  }
  if (options.NumberOfIterations < 0)
  {
    return Status::Error("NumberOfIterations must be 0 or more, got " +
      std::to_string(options.NumberOfIterations));
  }
  const int n = static_cast<int>(rest.rows());
  const Status indices = CheckTriangleIndices(triangles, n);
  if (!indices)
  {
    return indices;
  }

  // Bones: the non-empty segment ids in increasing order.
  const int numberOfIds = segments.maxCoeff() + 1;
  std::vector<int> boneOfSegment(numberOfIds, -1);
  for (int v = 0; v < n; ++v)
  {
    boneOfSegment[segments[v]] = 0;
  }
  result.BoneSegment.clear();
  for (int s = 0; s < numberOfIds; ++s)
  {
    if (boneOfSegment[s] == 0)
    {
      boneOfSegment[s] = static_cast<int>(result.BoneSegment.size());
      result.BoneSegment.push_back(s);
    }
  }
  const int numberOfBones = static_cast<int>(result.BoneSegment.size());
  if (options.NumberOfBones > 0 && options.NumberOfBones != numberOfBones)
  {
    return Status::Error(std::to_string(options.NumberOfBones) +
      " bones requested but the segmentation has " + std::to_string(numberOfBones) +
      " segments (one bone per segment)");
  }
  Labels bones(n);
  Eigen::VectorXi size = Eigen::VectorXi::Zero(numberOfBones);
  for (int v = 0; v < n; ++v)
  {
    bones[v] = boneOfSegment[segments[v]];
    ++size[bones[v]];
  }
  int root = 0;
  if (options.RootSegment >= 0)
  {
    if (options.RootSegment >= numberOfIds || boneOfSegment[options.RootSegment] < 0)
    {
      return Status::Error("the root segment " + std::to_string(options.RootSegment) +
        " has no vertices");
    }
    root = boneOfSegment[options.RootSegment];
  }
  else
  {
    size.maxCoeff(&root); // the first of the largest
  }
  result.NumberOfBones = numberOfBones;
  const int threads = ResolveThreadCount(options.NumberOfThreads);

  // Initial fit: the segments' Kabsch bones and their weights. The input is checked above, so
  // the evaluations below skip the public functions' checks of every frame.
  std::vector<Transform34> transforms;
  status = FitSegmentTransforms(rest, frames, bones, SkinningFit::Rigid, threads, transforms);
  if (!status)
  {
    return status;
  }
  MomentWeightFitLayout weightFitLayout;
  PrepareMomentWeightFit(frames, bones, triangles, threads, weightFitLayout);
  SkinningWeights weights;
  FitSkinningWeightsByMoments(
    rest, bones, weightFitLayout, transforms, options.MaxInfluences, nullptr, threads, weights);
  EvaluateCheckedLinearBlendSkinning(
    rest, frames, bones, transforms, weights, threads, result.Error);
  result.Transforms = transforms;
  result.Weights = weights;
  result.IterationERMS.assign(1, result.Error.ERMS);
  result.BestIteration = 0;

  for (int iteration = 1; iteration <= options.NumberOfIterations; ++iteration)
  {
    RefitBones(rest, frames, weights, numberOfBones, threads, transforms);
    SkinningWeights refitted;
    FitSkinningWeightsByMoments(rest, bones, weightFitLayout, transforms, options.MaxInfluences,
      &weights, threads, refitted);
    weights = std::move(refitted);
    SkinningErrorResult error;
    EvaluateCheckedLinearBlendSkinning(rest, frames, bones, transforms, weights, threads, error);
    result.IterationERMS.push_back(error.ERMS);
    if (error.ERMS < result.Error.ERMS)
    {
      result.Error = std::move(error);
      result.Transforms = transforms;
      result.Weights = weights;
      result.BestIteration = iteration;
    }
  }
  result.Error.Transforms = result.Transforms;
  BuildHierarchy(rest, triangles, bones, numberOfBones, root, result);
  return Status::Ok();
}
} // namespace animseg
