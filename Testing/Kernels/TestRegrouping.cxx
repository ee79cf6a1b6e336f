#include "animseg/Regrouping.h"

#include "animseg/AffineFit.h"
#include "animseg/MeshTopology.h"

#include "MotionMergeTestUtilities.h"

#include <gtest/gtest.h>

#include <vector>

using namespace animseg;
using animseg_test::ArticulatedTube;
using animseg_test::Grouped;
using animseg_test::MakeArticulatedTube;
using animseg_test::UnitStatistics;

namespace
{
constexpr int Around = 8;

/// Σ over groups of the affine residual, computed from the vertices (independent of the sums of
/// unit statistics that the search uses).
double GroupingError(const ArticulatedTube& tube, const Labels& grouped)
{
  double total = 0.0;
  for (const AffineFitStatistics& group : UnitStatistics(tube, grouped))
  {
    total += group.Residual();
  }
  return total;
}

struct Regrouped
{
  std::vector<int> GroupOf;
  RegroupingResult Result;
};

Regrouped Regroup(const ArticulatedTube& tube, const Labels& units, std::vector<int> groupOf)
{
  Regrouped out{ std::move(groupOf), RegroupingResult() };
  const VertexAdjacency adjacency =
    BuildVertexAdjacency(static_cast<int>(tube.Rest.rows()), tube.Faces);
  EXPECT_TRUE(RegroupSegments(adjacency, units, UnitStatistics(tube, units),
    RegroupingParameters(), out.GroupOf, out.Result));
  return out;
}
} // namespace

// Four rigid parts of two units each, grouped with every boundary one unit off: re-partitioning
// pairs of adjacent groups moves the units back, and the error drops to rounding.
TEST(Regrouping, RepartitionsRecoverShiftedParts)
{
  const ArticulatedTube tube = MakeArticulatedTube(4, 4, Around, 8);
  const Labels units = animseg_test::RingUnits(tube, Around, 2, 16);
  const Regrouped out = Regroup(tube, units, { 0, 1, 1, 2, 2, 3, 3, 3 });
  EXPECT_TRUE(animseg_test::SamePartition(Grouped(units, out.GroupOf), tube.Parts));
  EXPECT_GE(out.Result.Moves, 1);
  EXPECT_GT(out.Result.InitialError, 0.0);
  EXPECT_LE(out.Result.FinalError, 1e-12 * out.Result.InitialError);
}

// Two parts in one group and one part in two: no exchange between two groups repairs that, a
// merge of the split part's halves while the double group is split does.
TEST(Regrouping, MergeAndSplitRecoversParts)
{
  const ArticulatedTube tube = MakeArticulatedTube(4, 4, Around, 8);
  const Labels units = animseg_test::RingUnits(tube, Around, 2, 16);
  const Regrouped out = Regroup(tube, units, { 0, 0, 0, 0, 1, 1, 2, 3 });
  EXPECT_TRUE(animseg_test::SamePartition(Grouped(units, out.GroupOf), tube.Parts));
  EXPECT_EQ(out.Result.Moves, 1);
  EXPECT_LE(out.Result.FinalError, 1e-12 * out.Result.InitialError);
}

// Noisy parts, units that straddle the joints, many initial groupings (contiguous runs of
// units, and two tubes): the count stays exact, every group non-empty and connected on the mesh,
// the error never increases, and the reported errors are those of the groupings.
TEST(Regrouping, KeepsTheCountAndConnectivityAndNeverRaisesTheError)
{
  for (const bool twoTubes : { false, true })
  {
    const ArticulatedTube tube = MakeArticulatedTube(5, 5, Around, 10, 0.02, twoTubes);
    // 9 units per tube, across the joints
    const Labels units = animseg_test::RingUnits(tube, Around, 3, 25);
    const int count = units.maxCoeff() + 1;
    const int perTube = 9;
    int improved = 0;
    for (const int runLength : { 1, 2, 3, 4 })
    {
      for (const int offset : { 0, 1, 2 })
      {
        // Runs of units along each tube, the first run shortened by the offset.
        std::vector<int> groupOf(static_cast<size_t>(count));
        int group = -1;
        for (int u = 0; u < count; ++u)
        {
          const int position = u % perTube + offset;
          if (u % perTube == 0 || position % runLength == 0)
          {
            ++group;
          }
          groupOf[u] = group;
        }
        const int groups = group + 1;
        const Labels initial = Grouped(units, groupOf);
        const Regrouped out = Regroup(tube, units, groupOf);
        const Labels grouped = Grouped(units, out.GroupOf);
        EXPECT_EQ(animseg_test::CountLabels(grouped), groups);
        EXPECT_EQ(grouped.maxCoeff(), groups - 1);
        EXPECT_EQ(animseg_test::CountDisconnected(grouped, tube.Faces), 0);
        EXPECT_LE(out.Result.FinalError, out.Result.InitialError);
        const double initialError = GroupingError(tube, initial);
        const double finalError = GroupingError(tube, grouped);
        EXPECT_NEAR(out.Result.InitialError, initialError, 1e-9 * initialError);
        EXPECT_NEAR(out.Result.FinalError, finalError, 1e-9 * initialError);
        if (out.Result.Moves > 0)
        {
          ++improved;
          EXPECT_LT(finalError, initialError);
        }
        else
        {
          EXPECT_EQ(out.GroupOf, groupOf);
        }
      }
    }
    EXPECT_GT(improved, 0) << "no grouping was improved: the test would not test the moves";
  }
}

TEST(Regrouping, RejectsBadInput)
{
  const ArticulatedTube tube = MakeArticulatedTube(4, 4, Around, 8);
  const Labels units = animseg_test::RingUnits(tube, Around, 2, 16);
  const std::vector<AffineFitStatistics> statistics = UnitStatistics(tube, units);
  const VertexAdjacency adjacency =
    BuildVertexAdjacency(static_cast<int>(tube.Rest.rows()), tube.Faces);
  RegroupingResult result;
  auto fails = [&](const Labels& segments, const std::vector<AffineFitStatistics>& stats,
                 std::vector<int> groupOf, const RegroupingParameters& parameters) {
    const std::vector<int> given = groupOf;
    const Status status =
      RegroupSegments(adjacency, segments, stats, parameters, groupOf, result);
    EXPECT_EQ(groupOf, given) << "the grouping is left as it was";
    return !status && !status.Message().empty();
  };
  const RegroupingParameters defaults;
  EXPECT_TRUE(fails(units, statistics, { 0, 0, 1, 1, 2, 2, 3 }, defaults)) << "groups per unit";
  EXPECT_TRUE(fails(units, statistics, { 0, 1, 0, 1, 2, 2, 3, 3 }, defaults)) << "disconnected";
  EXPECT_TRUE(fails(units, statistics, { 0, 0, 2, 2, 3, 3, 4, 4 }, defaults)) << "empty group 1";
  EXPECT_TRUE(fails(units, statistics, { 0, 0, -1, 1, 2, 2, 3, 3 }, defaults)) << "negative";
  EXPECT_TRUE(fails(units.head(10), statistics, { 0, 0, 1, 1, 2, 2, 3, 3 }, defaults))
    << "labels per vertex";
  Labels outside = units;
  outside[0] = 8;
  EXPECT_TRUE(fails(outside, statistics, { 0, 0, 1, 1, 2, 2, 3, 3 }, defaults)) << "id range";
  Labels missing = units;
  for (Eigen::Index v = 0; v < missing.size(); ++v)
  {
    missing[v] = missing[v] == 3 ? 2 : missing[v];
  }
  EXPECT_TRUE(fails(missing, statistics, { 0, 0, 1, 1, 2, 2, 3, 3 }, defaults)) << "no vertex";
  RegroupingParameters parameters;
  parameters.MaximumEnumeratedUnits = 0;
  EXPECT_TRUE(fails(units, statistics, { 0, 0, 1, 1, 2, 2, 3, 3 }, parameters));
  parameters = RegroupingParameters();
  parameters.MaximumMoves = -1;
  EXPECT_TRUE(fails(units, statistics, { 0, 0, 1, 1, 2, 2, 3, 3 }, parameters));
}
