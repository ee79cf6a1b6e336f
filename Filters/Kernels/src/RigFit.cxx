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

/// The fits of RefitBones: the vertices of each bone and the frame-independent sums of its
/// fit (SumBone), from which each frame's fit of a bone (FitBone) is one pass over the bone's
/// vertices.
class BoneRefitter
{
public:
  BoneRefitter(const Points& rest, const SkinningWeights& weights, int numberOfBones,
    int numberOfFrames)
    : Rest(rest)
    , Weights(weights)
    , Influences(static_cast<int>(weights.Bones.cols()))
    , Frames(numberOfFrames)
    , Offsets(numberOfBones + 1, 0)
    , Centres(numberOfBones, Vector3::Zero())
    , WeightSquared(numberOfBones, 0.0)
    , SumX(numberOfBones, Vector3::Zero())
    , Pairs(numberOfBones)
  {
    this->ListMembers();
    this->WeightedOffset.resize(this->Offsets.back());
  }

  /// Rest centroid of bone b's vertices (the reference point of the cross-covariances), the
  /// frame-independent sums of the fit, each member's weighted offset from the centroid and the
  /// bone's pairs. The members are in vertex order, so the sums are added in the order of a
  /// vertex-by-vertex pass. Bones may be summed in parallel.
  void SumBone(int b)
  {
    const Points& rest = this->Rest;
    const SkinningWeights& weights = this->Weights;
    const int begin = this->Offsets[b], end = this->Offsets[b + 1];
    for (int j = begin; j < end; ++j)
    {
      this->Centres[b] += rest.row(this->Members[j]).transpose();
    }
    this->Centres[b] /= std::max(end - begin, 1);
    std::vector<BonePair>& list = this->Pairs[b];
    for (int j = begin; j < end; ++j)
    {
      const int v = this->Members[j];
      const double w = this->MemberWeight[j];
      const Eigen::Vector4d x(rest(v, 0), rest(v, 1), rest(v, 2), 1.0);
      const Vector3 d = x.head<3>() - this->Centres[b];
      this->WeightSquared[b] += w * w;
      this->SumX[b] += w * w * d;
      this->WeightedOffset[j] = w * d;
      for (int l = 0; l < this->Influences && weights.Bones(v, l) >= 0; ++l)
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

  /// Refits bone b in frame f (positions `a`) given the other bones' transforms of the frame.
  void FitBone(const Points& a, int f, int b, std::vector<Transform34>& bones) const
  {
    const int k = this->Frames;
    const int begin = this->Offsets[b], end = this->Offsets[b + 1];
    const double c = this->WeightSquared[b];
    if (begin == end || !(c > 0.0))
    {
      return;
    }
    // min sum_v || w (R x + t) - q ||^2 = sum_v w^2 || R x + t - q / w ||^2: weighted Kabsch
    // with weights w^2 and targets q / w, with the rest coordinates taken relative to the
    // bone's rest centroid (no cancellation in the cross-covariance).
    // Scalar accumulators: Eigen's fixed-size sums were kept in memory in this loop.
    double y[3] = { 0.0, 0.0, 0.0 };
    double yx[3][3] = { { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 } };
    for (int j = begin; j < end; ++j)
    {
      const double* position = a.row(this->Members[j]).data();
      const Vector3& offset = this->WeightedOffset[j];
      for (int row = 0; row < 3; ++row)
      {
        y[row] += this->MemberWeight[j] * position[row];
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
    for (const BonePair& pair : this->Pairs[b])
    {
      const Transform34& other = bones[static_cast<size_t>(pair.Other) * k + f];
      sumY -= other * pair.Sum;
      sumYX -= other * pair.Moment;
    }
    const Vector3 meanD = this->SumX[b] / c, meanY = sumY / c;
    const Eigen::Matrix3d cross = sumYX - c * meanY * meanD.transpose();
    const Vector3 meanX = this->Centres[b] + meanD;
    Transform34& t = bones[static_cast<size_t>(b) * k + f];
    t.leftCols<3>() = KabschRotation(cross);
    t.col(3) = meanY - t.leftCols<3>() * meanX;
  }

private:
  /// The vertices of each bone (CSR, vertex order) with their weight.
  void ListMembers()
  {
    const SkinningWeights& weights = this->Weights;
    const int n = static_cast<int>(this->Rest.rows());
    const int bones = static_cast<int>(this->Offsets.size()) - 1;
    for (int v = 0; v < n; ++v)
    {
      for (int i = 0; i < this->Influences && weights.Bones(v, i) >= 0; ++i)
      {
        ++this->Offsets[weights.Bones(v, i) + 1];
      }
    }
    for (int b = 0; b < bones; ++b)
    {
      this->Offsets[b + 1] += this->Offsets[b];
    }
    this->Members.resize(this->Offsets.back());
    this->MemberWeight.resize(this->Offsets.back());
    std::vector<int> fill(this->Offsets.begin(), this->Offsets.end() - 1);
    for (int v = 0; v < n; ++v)
    {
      for (int i = 0; i < this->Influences && weights.Bones(v, i) >= 0; ++i)
      {
        const int slot = fill[weights.Bones(v, i)]++;
        this->Members[slot] = v;
        this->MemberWeight[slot] = weights.Weights(v, i);
      }
    }
  }

  const Points& Rest;
  const SkinningWeights& Weights;
  const int Influences;
  const int Frames;
  std::vector<int> Offsets; ///< #bones + 1, into Members
  std::vector<int> Members;
  std::vector<double> MemberWeight;
  std::vector<Vector3> Centres;
  std::vector<double> WeightSquared;
  std::vector<Vector3> SumX;
  std::vector<Vector3> WeightedOffset; ///< of each member
  std::vector<std::vector<BonePair>> Pairs;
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
  const int k = static_cast<int>(frames.size());
  BoneRefitter refitter(rest, weights, numberOfBones, k);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int b = 0; b < numberOfBones; ++b)
  {
    refitter.SumBone(b);
  }
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int f = 0; f < k; ++f)
  {
    for (int b = 0; b < numberOfBones; ++b)
    {
      refitter.FitBone(frames[f], f, b, bones);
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

/// Per bone, the boundary length shared with each adjacent bone: (neighbour, length) pairs in
/// order of first appearance.
using BoundaryLengths = std::vector<std::vector<std::pair<int, double>>>;

/// The boundary lengths of the bones adjacent along `edges` (BoundaryEdges), accumulated in
/// edge order.
BoundaryLengths SumBoundaryLengths(const Points& rest, const Labels& bones,
  const std::vector<std::pair<int, int>>& edges, int numberOfBones)
{
  BoundaryLengths boundary(numberOfBones);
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
  return boundary;
}

/// The parents of a maximum spanning tree of the boundary lengths, by Prim from the root; other
/// pieces start at their largest bone and hang from the root. Returns which bones start a piece
/// (the root's first).
std::vector<char> SpanningTreeParents(
  const Labels& bones, const BoundaryLengths& boundary, int root, std::vector<int>& parent)
{
  const int numberOfBones = static_cast<int>(boundary.size());
  Eigen::VectorXi size = Eigen::VectorXi::Zero(numberOfBones);
  for (Eigen::Index v = 0; v < bones.size(); ++v)
  {
    ++size[bones[v]];
  }
  parent.assign(numberOfBones, -1);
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
        parent[start] = root;
      }
      pieceTop[start] = 1;
      next = start;
    }
    else
    {
      parent[next] = bestParent[next];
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
  return pieceTop;
}

/// Joints: the centroid of the vertices on the edges shared with the parent (each vertex once);
/// for the bone at the top of a piece, the centroid of its vertices.
void PlaceJoints(const Points& rest, const Labels& bones,
  const std::vector<std::pair<int, int>>& edges, const std::vector<char>& pieceTop,
  RigFitResult& result)
{
  const int n = static_cast<int>(rest.rows());
  const int numberOfBones = static_cast<int>(pieceTop.size());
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

/// Parents by a maximum spanning tree of the boundary lengths (see RigFit.h) and joints.
void BuildHierarchy(const Points& rest, const Triangles& triangles, const Labels& bones,
  int numberOfBones, int root, RigFitResult& result)
{
  const std::vector<std::pair<int, int>> edges = BoundaryEdges(triangles, bones);
  const BoundaryLengths boundary = SumBoundaryLengths(rest, bones, edges, numberOfBones);
  const std::vector<char> pieceTop = SpanningTreeParents(bones, boundary, root, result.Parent);
  result.Root = root;
  PlaceJoints(rest, bones, edges, pieceTop, result);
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
