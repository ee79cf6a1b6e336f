#include "animseg/SpectralGrouping.h"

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
} // namespace

// Exactly rigid parts of several units each: the units of one part merge at no cost, so the
// spectral grouping into as many groups as parts is the parts.
TEST(SpectralGrouping, RecoversRigidParts)
{
  for (const int parts : { 3, 5 })
  {
    const ArticulatedTube tube = MakeArticulatedTube(parts, 6, Around, 8);
    const Labels units = animseg_test::RingUnits(tube, Around, 2, 6 * parts);
    const VertexAdjacency adjacency =
      BuildVertexAdjacency(static_cast<int>(tube.Rest.rows()), tube.Faces);
    std::vector<int> groupOf;
    ASSERT_TRUE(GroupSegmentsSpectrally(
      adjacency, units, UnitStatistics(tube, units), parts, groupOf));
    EXPECT_TRUE(animseg_test::SamePartition(Grouped(units, groupOf), tube.Parts)) << parts;
  }
}

// Noisy parts, units across the joints, one or two tubes, every group count: the count is
// exact, every group non-empty and connected on the mesh, and the result deterministic.
TEST(SpectralGrouping, EveryCountIsExactConnectedAndDeterministic)
{
  for (const bool twoTubes : { false, true })
  {
    const ArticulatedTube tube = MakeArticulatedTube(5, 5, Around, 10, 0.02, twoTubes);
    const Labels units = animseg_test::RingUnits(tube, Around, 3, 25);
    const std::vector<AffineFitStatistics> statistics = UnitStatistics(tube, units);
    const VertexAdjacency adjacency =
      BuildVertexAdjacency(static_cast<int>(tube.Rest.rows()), tube.Faces);
    const int count = units.maxCoeff() + 1;
    for (int groups = twoTubes ? 2 : 1; groups <= count; ++groups)
    {
      std::vector<int> groupOf, again;
      ASSERT_TRUE(GroupSegmentsSpectrally(adjacency, units, statistics, groups, groupOf));
      ASSERT_TRUE(GroupSegmentsSpectrally(adjacency, units, statistics, groups, again));
      EXPECT_EQ(groupOf, again);
      const Labels grouped = Grouped(units, groupOf);
      EXPECT_EQ(animseg_test::CountLabels(grouped), groups);
      EXPECT_EQ(grouped.maxCoeff(), groups - 1);
      EXPECT_EQ(animseg_test::CountDisconnected(grouped, tube.Faces), 0) << groups;
    }
  }
}

TEST(SpectralGrouping, RejectsBadInput)
{
  const ArticulatedTube two = MakeArticulatedTube(3, 4, Around, 6, 0.0, true);
  const Labels units = animseg_test::RingUnits(two, Around, 2, 12);
  const std::vector<AffineFitStatistics> statistics = UnitStatistics(two, units);
  const VertexAdjacency adjacency =
    BuildVertexAdjacency(static_cast<int>(two.Rest.rows()), two.Faces);
  std::vector<int> groupOf;
  EXPECT_FALSE(GroupSegmentsSpectrally(adjacency, units, statistics, 1, groupOf))
    << "two separate tubes cannot form one connected group";
  EXPECT_FALSE(GroupSegmentsSpectrally(adjacency, units, statistics, 0, groupOf));
  EXPECT_FALSE(GroupSegmentsSpectrally(adjacency, units, statistics, 13, groupOf));
  EXPECT_FALSE(GroupSegmentsSpectrally(adjacency, units.head(5), statistics, 2, groupOf));
  EXPECT_TRUE(groupOf.empty()) << "nothing is written on failure";
  // More units than the dense eigen-decomposition is meant for.
  const ArticulatedTube many = MakeArticulatedTube(1, MaximumSpectralGroupingUnits + 1, 4, 3);
  Labels rings(many.Rest.rows());
  for (Eigen::Index v = 0; v < rings.size(); ++v)
  {
    rings[v] = static_cast<int>(v) / 4;
  }
  const VertexAdjacency manyAdjacency =
    BuildVertexAdjacency(static_cast<int>(many.Rest.rows()), many.Faces);
  const Status status =
    GroupSegmentsSpectrally(manyAdjacency, rings, UnitStatistics(many, rings), 2, groupOf);
  EXPECT_FALSE(status);
  EXPECT_NE(status.Message().find(std::to_string(MaximumSpectralGroupingUnits)), std::string::npos)
    << status.Message();
}
