#include "animseg/BoundaryRefinement.h"

#include "animseg/MotionMerge.h"
#include "animseg/Trajectories.h"

#include "KernelTestUtilities.h"
#include "MotionMergeTestUtilities.h"

#include <set>

using namespace animseg;
using animseg_test::ArticulatedTube;
using animseg_test::MakeArticulatedTube;

namespace
{
std::set<int> LabelSet(const Labels& labels)
{
  return std::set<int>(labels.data(), labels.data() + labels.size());
}

/// Runs the refinement one round at a time and checks the invariants after every round: no
/// segment split, none emptied (same id set), the directly evaluated error non-increasing, the
/// kernel's bookkeeping consistent with the direct evaluation. Returns the final labels.
Labels RefineCheckingEveryRound(const Points& rest, const PoseList& frames, const Triangles& faces,
  const Labels& start, int rounds, int* movedRounds = nullptr, int passes = 0)
{
  Labels current = start;
  const int disconnectedAtStart = animseg_test::CountDisconnected(start, faces);
  double previous = animseg_test::DirectSegmentationError(rest, frames, current);
  int moved = 0;
  for (int round = 0; round < rounds; ++round)
  {
    Labels next;
    BoundaryRefinementResult result;
    BoundaryRefinementParameters parameters;
    parameters.MaximumIterations = 1;
    parameters.MaximumPassesPerRound = passes;
    EXPECT_TRUE(RefineBoundaries(rest, frames, faces, current, parameters, next, result, 2));
    EXPECT_EQ(LabelSet(next), LabelSet(start)) << "round " << round << ": a segment was emptied";
    EXPECT_LE(animseg_test::CountDisconnected(next, faces), disconnectedAtStart)
      << "round " << round << ": a segment was split";
    const double error = animseg_test::DirectSegmentationError(rest, frames, next);
    EXPECT_LE(error, previous * (1.0 + 1e-12) + 1e-15) << "round " << round;
    EXPECT_NEAR(result.InitialError(), previous, 1e-9 * (1.0 + previous));
    EXPECT_NEAR(result.FinalError(), error, 1e-9 * (1.0 + error));
    if (result.Iterations == 1)
    {
      EXPECT_LT(result.FixedTransformErrors[0], result.Errors[0]);
      EXPECT_LE(result.Errors[1], result.FixedTransformErrors[0] * (1.0 + 1e-12) + 1e-15);
      // With one pass per round, the moved vertices are pairwise non-adjacent.
      std::vector<int> movedVertices;
      for (Eigen::Index v = 0; v < current.size(); ++v)
      {
        if (current[v] != next[v])
        {
          movedVertices.push_back(static_cast<int>(v));
        }
      }
      if (passes == 1)
      {
        EXPECT_EQ(static_cast<int>(movedVertices.size()), result.MovesPerRound[0]);
        EXPECT_EQ(result.PassesPerRound[0], 1);
      }
      const VertexAdjacency adjacency =
        BuildVertexAdjacency(static_cast<int>(current.size()), faces);
      for (const int v : passes == 1 ? movedVertices : std::vector<int>())
      {
        for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
        {
          EXPECT_EQ(current[*it], next[*it]) << "moved neighbours " << v << " and " << *it;
        }
      }
      ++moved;
    }
    else
    {
      EXPECT_TRUE(result.Converged);
      EXPECT_EQ(next, current);
      break;
    }
    previous = error;
    current = next;
  }
  if (movedRounds)
  {
    *movedRounds = moved;
  }
  return current;
}

/// The true parts with the part boundaries shifted by `shift` rings (a wrong but connected start).
Labels ShiftedParts(const ArticulatedTube& tube, int around, int ringsPerPart, int shift)
{
  Labels labels(tube.Parts.size());
  const int parts = tube.Parts.maxCoeff() + 1;
  for (Eigen::Index v = 0; v < labels.size(); ++v)
  {
    const int ring = static_cast<int>(v) / around;
    labels[v] = std::max(0, std::min(parts - 1, (ring + shift) / ringsPerPart));
  }
  return labels;
}
} // namespace

TEST(BoundaryRefinement, ManifoldRings)
{
  Points points;
  Triangles triangles;
  animseg_test::MakeGrid(4, 4, points, triangles);
  const std::vector<char> grid = ManifoldRingVertices(16, triangles);
  for (int v = 0; v < 16; ++v)
  {
    EXPECT_TRUE(grid[v]) << "grid vertex " << v << " (interior cycle or border path)";
  }
  // A bow tie: two triangles sharing only vertex 0: its link is two disjoint edges.
  Triangles bowtie(2, 3);
  bowtie << 0, 1, 2, 0, 3, 4;
  const std::vector<char> flags = ManifoldRingVertices(5, bowtie);
  EXPECT_FALSE(flags[0]);
  EXPECT_TRUE(flags[1]);
  // Three triangles on one edge (a fin): the edge's end vertices are non-manifold.
  Triangles fin(3, 3);
  fin << 0, 1, 2, 0, 1, 3, 0, 1, 4;
  const std::vector<char> finFlags = ManifoldRingVertices(5, fin);
  EXPECT_FALSE(finFlags[0]);
  EXPECT_FALSE(finFlags[1]);
}

TEST(BoundaryRefinement, RestoresShiftedPartBoundaries)
{
  const ArticulatedTube tube = MakeArticulatedTube(3, 6, 12, 10);
  for (int shift : { -2, 2 })
  {
    const Labels start = ShiftedParts(tube, 12, 6, shift);
    for (int passes : { 1, 0 })
    {
      int rounds = 0;
      const Labels refined = RefineCheckingEveryRound(
        tube.Rest, tube.Frames, tube.Faces, start, 20, &rounds, passes);
      EXPECT_TRUE(animseg_test::SamePartition(refined, tube.Parts)) << "shift " << shift;
      if (passes == 1)
      {
        EXPECT_GE(rounds, 2) << "one independent set per round moves a ring at most";
      }
      EXPECT_LT(animseg_test::DirectSegmentationError(tube.Rest, tube.Frames, refined), 1e-12);
    }
  }
}

TEST(BoundaryRefinement, InvariantsOnNoisyMergedSegmentations)
{
  const ArticulatedTube tube = MakeArticulatedTube(4, 5, 12, 8, 0.05);
  MotionMergeTree tree;
  ASSERT_TRUE(BuildMotionMergeTree(tube.Rest, tube.Frames, tube.Faces,
    SingleVertexLabels(static_cast<int>(tube.Rest.rows())), tree));
  for (int count : { 2, 4, 9, 25 })
  {
    Labels start;
    ASSERT_TRUE(tree.Cut(count, start));
    RefineCheckingEveryRound(tube.Rest, tube.Frames, tube.Faces, start, 10, nullptr, 1);
    RefineCheckingEveryRound(tube.Rest, tube.Frames, tube.Faces, start, 10, nullptr, 0);
  }
}

TEST(BoundaryRefinement, OpenBorderVerticesMoveWithoutSplitting)
{
  // A grid (open surface) in which every border vertex has a path link; two "parts" moving
  // differently, start with a wrong straight boundary.
  Points rest;
  Triangles faces;
  animseg_test::MakeGrid(10, 6, rest, faces);
  const int n = 60;
  PoseList frames(6, Points(n, 3));
  Labels truth(n), start(n);
  for (int v = 0; v < n; ++v)
  {
    const int i = v % 10;
    truth[v] = i < 5 ? 0 : 1;
    start[v] = i < 3 ? 0 : 1;
  }
  for (int f = 0; f < 6; ++f)
  {
    const double a = 0.3 * (f + 1);
    for (int v = 0; v < n; ++v)
    {
      const Eigen::Vector3d x = rest.row(v).transpose();
      Eigen::Vector3d y = x;
      if (truth[v] == 1) // rotate about the line x = 4.5 (the joint) around y
      {
        const double dx = x[0] - 4.5;
        y << 4.5 + std::cos(a) * dx, x[1], std::sin(a) * dx + 0.2 * f;
      }
      frames[f].row(v) = y.transpose();
    }
  }
  const Labels refined = RefineCheckingEveryRound(rest, frames, faces, start, 20);
  EXPECT_GT(animseg_test::MajorityAgreement(refined, truth), 0.95);
}

TEST(BoundaryRefinement, IdenticalForOneAndTwoThreadsAndCapped)
{
  const ArticulatedTube tube = MakeArticulatedTube(3, 6, 12, 8, 0.03);
  const Labels start = ShiftedParts(tube, 12, 6, 3);
  Labels one, two, capped;
  BoundaryRefinementResult r1, r2, rc;
  ASSERT_TRUE(RefineBoundaries(tube.Rest, tube.Frames, tube.Faces, start, 10, one, r1, 1));
  ASSERT_TRUE(RefineBoundaries(tube.Rest, tube.Frames, tube.Faces, start, 10, two, r2, 2));
  EXPECT_EQ(one, two);
  EXPECT_EQ(r1.Errors, r2.Errors);
  EXPECT_EQ(r1.MovesPerRound, r2.MovesPerRound);
  ASSERT_EQ(r1.Errors.size(), static_cast<size_t>(r1.Iterations + 1));
  for (size_t i = 1; i < r1.Errors.size(); ++i)
  {
    EXPECT_LE(r1.Errors[i], r1.Errors[i - 1]);
  }
  ASSERT_TRUE(RefineBoundaries(tube.Rest, tube.Frames, tube.Faces, start, 1, capped, rc, 1));
  EXPECT_EQ(rc.Iterations, 1);
  EXPECT_FALSE(rc.Converged);
  // Sparse, large ids are kept as they are.
  Labels sparse = start * 100000000 + Labels::Constant(start.size(), 7);
  Labels sparseOut;
  BoundaryRefinementResult rs;
  ASSERT_TRUE(RefineBoundaries(tube.Rest, tube.Frames, tube.Faces, sparse, 10, sparseOut, rs, 1));
  EXPECT_EQ(sparseOut, one * 100000000 + Labels::Constant(start.size(), 7));
  // Zero rounds only evaluates.
  ASSERT_TRUE(RefineBoundaries(tube.Rest, tube.Frames, tube.Faces, start, 0, capped, rc, 1));
  EXPECT_EQ(capped, start);
  EXPECT_EQ(rc.Errors.size(), 1u);
}

TEST(BoundaryRefinement, RejectsBadInput)
{
  const ArticulatedTube tube = MakeArticulatedTube(2, 3, 8, 4);
  Labels out;
  BoundaryRefinementResult result;
  Status s = RefineBoundaries(
    tube.Rest, tube.Frames, tube.Faces, tube.Parts.head(5), 10, out, result);
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("labels"), std::string::npos) << s.Message();
  Labels negative = tube.Parts;
  negative[2] = -1;
  s = RefineBoundaries(tube.Rest, tube.Frames, tube.Faces, negative, 10, out, result);
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("negative"), std::string::npos) << s.Message();
  EXPECT_FALSE(RefineBoundaries(tube.Rest, tube.Frames, tube.Faces, tube.Parts, -1, out, result));
  EXPECT_FALSE(RefineBoundaries(tube.Rest, PoseList(), tube.Faces, tube.Parts, 10, out, result));
}

// The statistics overload: statistics handed out are those of the refined segments; handed in
// (here the computed ones) they replace the computation and give the same refinement; the
// refinement mesh built once gives the results of the triangles overload.
TEST(BoundaryRefinement, StatisticsHandedInAndOut)
{
  const ArticulatedTube tube = MakeArticulatedTube(3, 6, 12, 8, 0.03);
  const Labels start = ShiftedParts(tube, 12, 6, 3);
  Trajectories trajectories;
  ASSERT_TRUE(trajectories.Assign(tube.Rest, tube.Frames));
  RefinementMesh mesh;
  ASSERT_TRUE(BuildRefinementMesh(static_cast<int>(tube.Rest.rows()), tube.Faces, mesh));
  const BoundaryRefinementParameters parameters;
  Labels plain, handedOut, handedIn;
  BoundaryRefinementResult r0, r1, r2;
  ASSERT_TRUE(
    RefineBoundaries(tube.Rest, tube.Frames, tube.Faces, start, parameters, plain, r0, 1));
  std::vector<AffineFitStatistics> statistics;
  ASSERT_TRUE(
    RefineBoundaries(trajectories, mesh, start, parameters, handedOut, r1, statistics, 1));
  EXPECT_EQ(handedOut, plain);
  EXPECT_EQ(r1.Errors, r0.Errors);
  const int segments = start.maxCoeff() + 1;
  ASSERT_EQ(static_cast<int>(statistics.size()), segments);
  std::vector<AffineFitStatistics> computed;
  ASSERT_TRUE(AffineFitStatistics::ComputeSegments(trajectories, handedOut, segments, computed, 1));
  double total = 0.0;
  for (int s = 0; s < segments; ++s)
  {
    EXPECT_EQ(statistics[s].Weight(), computed[s].Weight());
    EXPECT_NEAR(statistics[s].Residual(), computed[s].Residual(),
      1e-9 * (1.0 + computed[s].Residual()));
    total += statistics[s].Residual();
  }
  EXPECT_NEAR(total, r1.FinalError(), 1e-12 * (1.0 + total));

  std::vector<AffineFitStatistics> given;
  ASSERT_TRUE(AffineFitStatistics::ComputeSegments(trajectories, start, segments, given, 1));
  ASSERT_TRUE(RefineBoundaries(trajectories, mesh, start, parameters, handedIn, r2, given, 1));
  EXPECT_EQ(handedIn, plain);
  EXPECT_EQ(r2.Errors, r0.Errors);

  // By id: labels 0..S-1 and one statistics per segment.
  Labels out;
  BoundaryRefinementResult result;
  std::vector<AffineFitStatistics> none;
  const Labels sparse = start * 2;
  Status s = RefineBoundaries(trajectories, mesh, sparse, parameters, out, result, none, 1);
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("labels 0.."), std::string::npos) << s.Message();
  std::vector<AffineFitStatistics> tooFew(2, AffineFitStatistics(trajectories.NumberOfFrames()));
  s = RefineBoundaries(trajectories, mesh, start, parameters, out, result, tooFew, 1);
  EXPECT_FALSE(s);
  std::vector<AffineFitStatistics> wrongFrames(
    static_cast<size_t>(segments), AffineFitStatistics(3));
  s = RefineBoundaries(trajectories, mesh, start, parameters, out, result, wrongFrames, 1);
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("frames"), std::string::npos) << s.Message();
}

namespace
{
/// The refinement as the header specifies it, without any of the kernel's shortcuts (statistics
/// recomputed every round, every vertex evaluated in every pass, nothing cached or skipped).
Labels ReferenceRefinement(const ArticulatedTube& tube, Labels labels, int rounds)
{
  const int n = static_cast<int>(tube.Rest.rows());
  const VertexAdjacency adjacency = BuildVertexAdjacency(n, tube.Faces);
  const VertexTriangles incident = BuildVertexTriangles(n, tube.Faces);
  const std::vector<char> movable = ManifoldRingVertices(n, tube.Faces);
  const int segments = labels.maxCoeff() + 1;
  for (int round = 0; round < rounds; ++round)
  {
    std::vector<AffineFitStatistics> stats;
    EXPECT_TRUE(
      AffineFitStatistics::ComputeSegments(tube.Rest, tube.Frames, labels, segments, stats, 1));
    std::vector<AffineTransforms> fits(static_cast<size_t>(segments));
    for (int s = 0; s < segments; ++s)
    {
      stats[s].Solve(fits[s]);
    }
    int roundMoves = 0;
    while (true)
    {
      std::vector<int> target(static_cast<size_t>(n), -1);
      std::vector<double> gain(static_cast<size_t>(n), 0.0);
      std::vector<int> candidates;
      for (int v = 0; v < n; ++v)
      {
        const int s = labels[v];
        std::set<int> others;
        int same = 0;
        for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
        {
          if (labels[*it] == s)
          {
            ++same;
          }
          else
          {
            others.insert(labels[*it]);
          }
        }
        int internal = 0;
        for (int i = incident.Offsets[v]; i < incident.Offsets[v + 1]; ++i)
        {
          int inSegment = 0;
          for (int c = 0; c < 3; ++c)
          {
            const int u = tube.Faces(incident.Triangles[i], c);
            inSegment += u != v && labels[u] == s;
          }
          internal += inSegment == 2;
        }
        if (!movable[v] || others.empty() || same == 0 || internal != same - 1)
        {
          continue;
        }
        const double own = VertexResidual(v, tube.Rest, tube.Frames, fits[s]);
        double best = own;
        for (const int t : others)
        {
          const double r = VertexResidual(v, tube.Rest, tube.Frames, fits[t]);
          if (r < best)
          {
            best = r;
            target[v] = t;
          }
        }
        if (target[v] >= 0)
        {
          gain[v] = own - best;
          candidates.push_back(v);
        }
      }
      std::stable_sort(candidates.begin(), candidates.end(),
        [&gain](int x, int y) { return gain[x] > gain[y] || (gain[x] == gain[y] && x < y); });
      std::vector<char> blocked(static_cast<size_t>(n), 0);
      int moves = 0;
      for (const int v : candidates)
      {
        if (blocked[v])
        {
          continue;
        }
        blocked[v] = 1;
        for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
        {
          blocked[*it] = 1;
        }
        labels[v] = target[v];
        ++moves;
      }
      if (moves == 0)
      {
        break;
      }
      roundMoves += moves;
    }
    if (roundMoves == 0)
    {
      break;
    }
  }
  return labels;
}
} // namespace

// The kernel's shortcuts (statistics updated move by move, work lists, cached and bounded
// residuals, skipped vertices) change no decision: the same labels as the plain refinement.
TEST(BoundaryRefinement, SameLabelsAsThePlainRefinement)
{
  for (const int shift : { 2, 3 })
  {
    const ArticulatedTube tube = MakeArticulatedTube(4, 6, 12, 8, 0.03);
    const Labels start = ShiftedParts(tube, 12, 6, shift);
    for (const int rounds : { 1, 3, 10 })
    {
      Labels refined;
      BoundaryRefinementResult result;
      ASSERT_TRUE(
        RefineBoundaries(tube.Rest, tube.Frames, tube.Faces, start, rounds, refined, result, 1));
      EXPECT_GT(result.MovedVertices, 0);
      EXPECT_EQ(refined, ReferenceRefinement(tube, start, rounds))
        << "shift " << shift << ", " << rounds << " rounds";
    }
  }
}
