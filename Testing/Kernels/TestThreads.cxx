#include "animseg/PoseFeatures.h"
#include "animseg/Threads.h"

#include "ArticulatedTestMeshes.h"

#include <gtest/gtest.h>

using namespace animseg;
using namespace animseg_test;

TEST(Threads, CountsAreClampedToTheMaximum)
{
  EXPECT_EQ(ResolveThreadCount(3), 3);
  EXPECT_EQ(ResolveThreadCount(MaximumThreadCount), MaximumThreadCount);
  EXPECT_EQ(ResolveThreadCount(100000), MaximumThreadCount);
  EXPECT_GE(ResolveThreadCount(0), 1);
  EXPECT_LE(ResolveThreadCount(0), MaximumThreadCount);

  const int previous = GetNumberOfThreads();
  SetNumberOfThreads(100000);
  EXPECT_EQ(ResolveThreadCount(0), MaximumThreadCount);
  SetNumberOfThreads(-5);
  EXPECT_EQ(GetNumberOfThreads(), 0);
  SetNumberOfThreads(previous);
}

TEST(Threads, AHugeCountRunsAKernelWithTheSameResult)
{
  Points rest;
  Triangles triangles;
  MakeBumpyGrid(12, 9, rest, triangles);
  const Points pose = FoldStrip(rest, { 5.5 }, { 0.7 });
  PoseFeatureSelection selection;
  selection.RotationAngle = true;
  PoseFeatureValues one, many;
  ASSERT_TRUE(ComputePoseFeatures(rest, pose, triangles, selection, one, 1));
  ASSERT_TRUE(ComputePoseFeatures(rest, pose, triangles, selection, many, 100000));
  EXPECT_EQ(one.RotationAngle, many.RotationAngle);
}
