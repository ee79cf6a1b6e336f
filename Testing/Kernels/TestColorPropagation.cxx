#include "animseg/ColorPropagation.h"

#include "ColorTestUtilities.h"
#include "KernelTestUtilities.h"

#include <gtest/gtest.h>

#include <array>
#include <set>

using namespace animseg;

namespace
{
/// Blocks of b by b vertices on an nx by ny grid.
Labels GridBlocks(int nx, int ny, int b)
{
  Labels labels(nx * ny);
  const int bx = (nx + b - 1) / b;
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      labels[j * nx + i] = (j / b) * bx + i / b;
    }
  }
  return labels;
}

/// The palette index of the segment that holds vertex v.
int ColorOf(const SegmentColoring& c, int v)
{
  return c.VertexColorIndex[v];
}
} // namespace

TEST(ColorPropagation, PaletteWheelValues)
{
  const std::array<std::array<int, 3>, 12> expected = { { { 255, 0, 0 }, { 0, 255, 0 },
    { 0, 0, 255 }, { 255, 255, 0 }, { 0, 255, 255 }, { 255, 0, 255 }, { 255, 128, 0 },
    { 0, 255, 128 }, { 128, 0, 255 }, { 128, 255, 0 }, { 0, 128, 255 }, { 255, 0, 128 } } };
  for (int i = 0; i < 12; ++i)
  {
    unsigned char rgb[3];
    PaletteColor(i, rgb);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(rgb[c], expected[i][c]) << "colour " << i << " component " << c;
    }
  }
  unsigned char rgb[3];
  PaletteColor(12, rgb); // ring 1: darker red
  EXPECT_EQ(rgb[0], 141);
  EXPECT_EQ(rgb[1], 0);
  PaletteColor(24, rgb); // ring 2: lighter red
  EXPECT_EQ(rgb[0], 255);
  EXPECT_EQ(rgb[1], 127);
  PaletteColor(-1, rgb);
  EXPECT_EQ(rgb[0], 128);
  EXPECT_EQ(rgb[2], 128);
}

TEST(ColorPropagation, PaletteColorsAreDistinct)
{
  std::set<std::array<int, 3>> seen;
  for (int i = 0; i < 256; ++i)
  {
    unsigned char rgb[3];
    PaletteColor(i, rgb);
    EXPECT_TRUE(seen.insert({ rgb[0], rgb[1], rgb[2] }).second) << "colour " << i << " repeats";
  }
}

TEST(ColorPropagation, GridBlocksNoAdjacentPairAlike)
{
  Points P;
  Triangles F;
  animseg_test::MakeGrid(30, 30, P, F);
  const Labels segments = GridBlocks(30, 30, 5); // 36 blocks, each with up to 8 neighbours
  SegmentColoring coloring;
  ASSERT_TRUE(ColorSegments(F, segments, coloring).IsOk());
  EXPECT_EQ(coloring.SegmentLabel.size(), 36u);
  int pairs = 0;
  EXPECT_EQ(animseg_test::CountColorConflicts(F, segments, coloring.VertexColorIndex, &pairs), 0);
  EXPECT_GT(pairs, 36);
  EXPECT_LE(coloring.NumberOfColors, 12);
  // Uniform per segment.
  for (Eigen::Index v = 0; v < segments.size(); ++v)
  {
    EXPECT_EQ(coloring.VertexColorIndex[v],
      coloring.VertexColorIndex[segments[v] == segments[0] ? 0 : v]);
  }
  // The first segment in the order (all 25 vertices; ties by smallest vertex: block 0) is red.
  EXPECT_EQ(ColorOf(coloring, 0), 0);
}

TEST(ColorPropagation, MoreThanTwelveMutuallyAdjacentSegments)
{
  for (int n : { 12, 13, 15, 30 })
  {
    Points P;
    Triangles F;
    Labels segments;
    animseg_test::MakeCompleteSegmentGraph(n, P, F, segments);
    SegmentColoring coloring;
    ASSERT_TRUE(ColorSegments(F, segments, coloring).IsOk());
    EXPECT_EQ(animseg_test::CountColorConflicts(F, segments, coloring.VertexColorIndex), 0)
      << "n = " << n;
    std::set<int> used(coloring.SegmentColorIndex.begin(), coloring.SegmentColorIndex.end());
    EXPECT_EQ(static_cast<int>(used.size()), n) << "K_n needs n colours";
    EXPECT_EQ(coloring.NumberOfColors, n) << "the wheel first, then the next rings in order";
    // The RGB colours are distinct too.
    const Colors rgb = ColorIndicesToRGB(coloring.VertexColorIndex);
    std::set<std::array<int, 3>> rgbs;
    for (int i = 0; i < n; ++i)
    {
      rgbs.insert({ rgb(i, 0), rgb(i, 1), rgb(i, 2) });
    }
    EXPECT_EQ(static_cast<int>(rgbs.size()), n);
  }
}

TEST(ColorPropagation, FanHubWithManyNeighbours)
{
  // A wheel: hub vertex 0 and a rim of 40 vertices, each its own segment: the hub has 40
  // neighbours; 3 colours suffice for the rim, the hub needs one more.
  const int rim = 40;
  Points P(rim + 1, 3);
  Triangles F(rim, 3);
  P.row(0) << 0, 0, 0;
  for (int i = 0; i < rim; ++i)
  {
    P.row(i + 1) << std::cos(i * 0.157), std::sin(i * 0.157), 0;
    F.row(i) << 0, 1 + i, 1 + (i + 1) % rim;
  }
  Labels segments(rim + 1);
  for (int i = 0; i <= rim; ++i)
  {
    segments[i] = 1000 - 7 * i;
  }
  SegmentColoring coloring;
  ASSERT_TRUE(ColorSegments(F, segments, coloring).IsOk());
  EXPECT_EQ(animseg_test::CountColorConflicts(F, segments, coloring.VertexColorIndex), 0);
  EXPECT_LE(coloring.NumberOfColors, 12);
}

TEST(ColorPropagation, DeterministicAndRenumberingInvariant)
{
  Points P;
  Triangles F;
  animseg_test::MakeGrid(40, 25, P, F);
  const Labels segments = animseg_test::BfsRegions(static_cast<int>(P.rows()), F, 23, 7);
  SegmentColoring one, two, renumbered;
  ASSERT_TRUE(ColorSegments(F, segments, one, ColoringOptions(), 1).IsOk());
  ASSERT_TRUE(ColorSegments(F, segments, two, ColoringOptions(), 2).IsOk());
  EXPECT_EQ(one.VertexColorIndex, two.VertexColorIndex);
  Labels permuted(segments.size());
  for (Eigen::Index v = 0; v < segments.size(); ++v)
  {
    permuted[v] = (segments[v] * 7919 + 13) % 100003 + 50000; // a different numbering
  }
  ASSERT_TRUE(ColorSegments(F, permuted, renumbered).IsOk());
  EXPECT_EQ(one.VertexColorIndex, renumbered.VertexColorIndex);
  EXPECT_EQ(animseg_test::CountColorConflicts(F, segments, one.VertexColorIndex), 0);

  // Propagation too.
  const Labels next = animseg_test::BfsRegions(static_cast<int>(P.rows()), F, 31, 8);
  SegmentColoring a, b;
  ASSERT_TRUE(PropagateSegmentColors(F, segments, one.VertexColorIndex, next, a, ColoringOptions(), 1).IsOk());
  ASSERT_TRUE(PropagateSegmentColors(F, permuted, one.VertexColorIndex, next, b, ColoringOptions(), 2).IsOk());
  EXPECT_EQ(a.VertexColorIndex, b.VertexColorIndex);
}

TEST(ColorPropagation, IdenticalSegmentationKeepsItsColours)
{
  Points P;
  Triangles F;
  animseg_test::MakeGrid(30, 30, P, F);
  const Labels segments = animseg_test::BfsRegions(static_cast<int>(P.rows()), F, 17, 3);
  SegmentColoring first, second;
  ASSERT_TRUE(ColorSegments(F, segments, first).IsOk());
  Labels relabelled = segments.array() + 100;
  ASSERT_TRUE(PropagateSegmentColors(F, segments, first.VertexColorIndex, relabelled, second).IsOk());
  EXPECT_EQ(first.VertexColorIndex, second.VertexColorIndex);
  EXPECT_EQ(second.NumberOfInherited, static_cast<int>(second.SegmentLabel.size()));
}

TEST(ColorPropagation, SplitSegmentKeepsItsColourOnTheLargerHalf)
{
  Points P;
  Triangles F;
  animseg_test::MakeGrid(20, 10, P, F);
  const int nx = 20;
  Labels before(P.rows()), after(P.rows());
  for (int j = 0; j < 10; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      before[j * nx + i] = i < 8 ? 0 : 1;               // left 8 columns, right 12 columns
      after[j * nx + i] = i < 8 ? 5 : (i < 15 ? 6 : 7); // right part split 7 + 5 columns
    }
  }
  SegmentColoring c0, c1;
  ASSERT_TRUE(ColorSegments(F, before, c0).IsOk());
  ASSERT_TRUE(PropagateSegmentColors(F, before, c0.VertexColorIndex, after, c1).IsOk());
  const int left = 0, right = 19, middle = 10;
  EXPECT_EQ(ColorOf(c1, left), ColorOf(c0, left)) << "unchanged segment keeps its colour";
  EXPECT_EQ(ColorOf(c1, middle), ColorOf(c0, right)) << "the larger half keeps the colour";
  EXPECT_NE(ColorOf(c1, right), ColorOf(c0, right)) << "the smaller half gets a new colour";
  EXPECT_EQ(animseg_test::CountColorConflicts(F, after, c1.VertexColorIndex), 0);
  EXPECT_EQ(c1.NumberOfInherited, 2);

  // The other way round (the larger half on the right) gives the colour to the right.
  for (int j = 0; j < 10; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      after[j * nx + i] = i < 8 ? 5 : (i < 12 ? 6 : 7); // 4 + 8 columns
    }
  }
  ASSERT_TRUE(PropagateSegmentColors(F, before, c0.VertexColorIndex, after, c1).IsOk());
  EXPECT_EQ(ColorOf(c1, right), ColorOf(c0, right));
  EXPECT_NE(ColorOf(c1, middle), ColorOf(c0, right));
}

TEST(ColorPropagation, MergedSegmentTakesTheColourOfItsLargestPart)
{
  Points P;
  Triangles F;
  animseg_test::MakeGrid(20, 10, P, F);
  Labels before(P.rows()), after(P.rows());
  for (int j = 0; j < 10; ++j)
  {
    for (int i = 0; i < 20; ++i)
    {
      before[j * 20 + i] = i < 5 ? 0 : (i < 8 ? 1 : 2); // 5, 3, 12 columns
      after[j * 20 + i] = i < 8 ? 0 : 2;                // the first two merged
    }
  }
  SegmentColoring c0, c1;
  ASSERT_TRUE(ColorSegments(F, before, c0).IsOk());
  ASSERT_TRUE(PropagateSegmentColors(F, before, c0.VertexColorIndex, after, c1).IsOk());
  EXPECT_EQ(ColorOf(c1, 0), ColorOf(c0, 0));
  EXPECT_EQ(ColorOf(c1, 19), ColorOf(c0, 19));
}

TEST(ColorPropagation, InheritedColourThatWouldClashIsNotTaken)
{
  // Before: three columns A | B | C where A and C share a colour (they are not adjacent).
  // After: B vanishes into A and C, which become adjacent: they can no longer share it.
  Points P;
  Triangles F;
  animseg_test::MakeGrid(21, 6, P, F);
  Labels before(P.rows()), after(P.rows());
  for (int j = 0; j < 6; ++j)
  {
    for (int i = 0; i < 21; ++i)
    {
      before[j * 21 + i] = i < 10 ? 0 : (i < 11 ? 1 : 2);
      after[j * 21 + i] = i < 11 ? 0 : 2;
    }
  }
  Labels colorIndex(P.rows());
  for (Eigen::Index v = 0; v < P.rows(); ++v)
  {
    colorIndex[v] = before[v] == 1 ? 1 : 0; // A and C red, B green
  }
  SegmentColoring c1;
  ASSERT_TRUE(PropagateSegmentColors(F, before, colorIndex, after, c1).IsOk());
  EXPECT_EQ(animseg_test::CountColorConflicts(F, after, c1.VertexColorIndex), 0);
  EXPECT_EQ(ColorOf(c1, 0), 0) << "the first claim (the larger overlap, ties by size) wins";
  EXPECT_EQ(ColorOf(c1, 20), 1) << "the other cannot inherit red and gets the next free colour";
}

TEST(ColorPropagation, SequenceOfRandomSegmentationsStaysValid)
{
  Points P;
  Triangles F;
  animseg_test::MakeGrid(35, 35, P, F);
  std::vector<Labels> sequence;
  for (int i = 0; i < 8; ++i)
  {
    sequence.push_back(animseg_test::BfsRegions(static_cast<int>(P.rows()), F, 10 + 4 * i, 100 + i));
  }
  std::vector<SegmentColoring> one, two;
  ASSERT_TRUE(ColorSegmentationSequence(F, sequence, one, ColoringOptions(), 1).IsOk());
  ASSERT_TRUE(ColorSegmentationSequence(F, sequence, two, ColoringOptions(), 2).IsOk());
  ASSERT_EQ(one.size(), sequence.size());
  for (size_t i = 0; i < sequence.size(); ++i)
  {
    EXPECT_EQ(animseg_test::CountColorConflicts(F, sequence[i], one[i].VertexColorIndex), 0) << i;
    EXPECT_EQ(one[i].VertexColorIndex, two[i].VertexColorIndex);
    if (i > 0)
    {
      EXPECT_GT(one[i].NumberOfInherited, 0);
    }
  }
}

TEST(ColorPropagation, WithoutSecondRingStillValid)
{
  Points P;
  Triangles F;
  animseg_test::MakeGrid(30, 30, P, F);
  const Labels segments = animseg_test::BfsRegions(static_cast<int>(P.rows()), F, 40, 5);
  ColoringOptions options;
  options.AvoidSecondRing = false;
  SegmentColoring coloring;
  ASSERT_TRUE(ColorSegments(F, segments, coloring, options).IsOk());
  EXPECT_EQ(animseg_test::CountColorConflicts(F, segments, coloring.VertexColorIndex), 0);
}

TEST(ColorPropagation, ErrorsOnBadInput)
{
  Points P;
  Triangles F;
  animseg_test::MakeGrid(4, 4, P, F);
  Labels segments = Labels::Zero(16);
  SegmentColoring coloring;
  segments[3] = -2;
  Status status = ColorSegments(F, segments, coloring);
  EXPECT_FALSE(status.IsOk());
  EXPECT_NE(status.Message().find("vertex 3"), std::string::npos) << status.Message();
  segments[3] = 0;
  Triangles bad = F;
  bad(2, 1) = 16;
  status = ColorSegments(bad, segments, coloring);
  EXPECT_FALSE(status.IsOk());
  EXPECT_NE(status.Message().find("triangle 2"), std::string::npos) << status.Message();
  status = PropagateSegmentColors(F, Labels::Zero(15), Labels::Zero(16), segments, coloring);
  EXPECT_FALSE(status.IsOk());
  std::vector<SegmentColoring> colorings;
  EXPECT_FALSE(ColorSegmentationSequence(F, {}, colorings).IsOk());
  EXPECT_FALSE(ColorSegmentationSequence(F, { segments, Labels::Zero(3) }, colorings).IsOk());
}

TEST(ColorPropagation, HorseRegionsAt10_18_40Segments)
{
  const std::string dir = animseg_test::SharedDataDirectory();
  Points P;
  Triangles F;
  if (dir.empty() || !animseg_test::ReadObj(dir + "/horse-gallop/0001.obj", P, F))
  {
    GTEST_SKIP() << "horse-gallop/0001.obj not found (ANIMSEG_SHARED_DATA)";
  }
  const int n = static_cast<int>(P.rows());
  std::vector<Labels> resolutions;
  for (int k : { 10, 18, 40 })
  {
    const Labels segments = animseg_test::BfsRegions(n, F, k, static_cast<std::uint32_t>(k));
    SegmentColoring coloring;
    ASSERT_TRUE(ColorSegments(F, segments, coloring).IsOk());
    int pairs = 0;
    EXPECT_EQ(animseg_test::CountColorConflicts(F, segments, coloring.VertexColorIndex, &pairs), 0)
      << k << " segments";
    EXPECT_GE(static_cast<int>(coloring.SegmentLabel.size()), k);
    EXPECT_GT(pairs, 0);
    EXPECT_LE(coloring.NumberOfColors, 12);
    resolutions.push_back(segments);
  }
  // One pose at three resolutions, propagated 10 -> 18 -> 40.
  std::vector<SegmentColoring> colorings;
  ASSERT_TRUE(ColorSegmentationSequence(F, resolutions, colorings).IsOk());
  for (size_t i = 0; i < resolutions.size(); ++i)
  {
    EXPECT_EQ(animseg_test::CountColorConflicts(F, resolutions[i], colorings[i].VertexColorIndex), 0);
  }
}

TEST(ColorPropagation, LargeMeshDeterministicForThreadCounts)
{
  // Above the size where the loops run in parallel (2^18 vertices and triangles).
  Points P;
  Triangles F;
  animseg_test::MakeGrid(520, 520, P, F);
  const Labels a = animseg_test::BfsRegions(static_cast<int>(P.rows()), F, 300, 9);
  const Labels b = animseg_test::BfsRegions(static_cast<int>(P.rows()), F, 340, 10);
  std::vector<SegmentColoring> one, two;
  ASSERT_TRUE(ColorSegmentationSequence(F, { a, b }, one, ColoringOptions(), 1).IsOk());
  ASSERT_TRUE(ColorSegmentationSequence(F, { a, b }, two, ColoringOptions(), 2).IsOk());
  EXPECT_EQ(one[0].VertexColorIndex, two[0].VertexColorIndex);
  EXPECT_EQ(one[1].VertexColorIndex, two[1].VertexColorIndex);
  EXPECT_EQ(animseg_test::CountColorConflicts(F, b, one[1].VertexColorIndex), 0);
  EXPECT_EQ(ColorIndicesToRGB(one[1].VertexColorIndex, 1), ColorIndicesToRGB(one[1].VertexColorIndex, 2));
}
