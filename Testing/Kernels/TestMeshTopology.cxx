#include "animseg/MeshTopology.h"

#include "KernelTestUtilities.h"

#include <set>

using namespace animseg;

TEST(MeshTopology, GridAdjacencyCountsEdges)
{
  Points points;
  Triangles triangles;
  animseg_test::MakeGrid(4, 3, points, triangles);
  const VertexAdjacency adjacency = BuildVertexAdjacency(12, triangles);
  // 3 rows of 3 horizontal edges, 4 columns of 2 vertical edges, 6 diagonals.
  EXPECT_EQ(adjacency.NumberOfEdges(), 9 + 8 + 6);
  EXPECT_EQ(UniqueEdges(adjacency).rows(), 23);
  for (int v = 0; v < 12; ++v)
  {
    std::set<int> seen(adjacency.Begin(v), adjacency.End(v));
    EXPECT_EQ(static_cast<int>(seen.size()), adjacency.Degree(v)) << "duplicates at " << v;
    EXPECT_EQ(seen.count(v), 0u);
  }
}

TEST(MeshTopology, ComponentsFollowKeptEdgesOnly)
{
  Points points;
  Triangles triangles;
  animseg_test::MakeGrid(4, 4, points, triangles);
  const VertexAdjacency adjacency = BuildVertexAdjacency(16, triangles);
  Labels all;
  EXPECT_EQ(ConnectedComponents(adjacency, all), 1);
  // Cut between column 1 and column 2: two components, numbered by their smallest vertex.
  Labels cut;
  const int count = ConnectedComponents(
    adjacency, [](int u, int v) { return (u % 4 < 2) == (v % 4 < 2); }, cut);
  EXPECT_EQ(count, 2);
  for (int v = 0; v < 16; ++v)
  {
    EXPECT_EQ(cut[v], v % 4 < 2 ? 0 : 1);
  }
}

TEST(MeshTopology, AreasSumToMeshArea)
{
  Points points;
  Triangles triangles;
  animseg_test::MakeGrid(5, 3, points, triangles);
  EXPECT_NEAR(TriangleAreas(points, triangles).sum(), 8.0, 1e-12);
  EXPECT_NEAR(VertexAreas(points, triangles).sum(), 8.0, 1e-12);
}

TEST(MeshTopology, UnionFindIsDeterministic)
{
  UnionFind sets(6);
  EXPECT_TRUE(sets.Union(4, 5));
  EXPECT_TRUE(sets.Union(1, 4));
  EXPECT_FALSE(sets.Union(5, 1));
  EXPECT_EQ(sets.Find(1), sets.Find(5));
  EXPECT_NE(sets.Find(0), sets.Find(1));
  Labels labels(5);
  labels << 7, 3, 7, 9, 3;
  EXPECT_EQ(CompactLabels(labels), 3);
  EXPECT_EQ(labels, (Labels(5) << 0, 1, 0, 2, 1).finished());
  // Ids far beyond the count take the hash map instead of a table: the same renumbering.
  labels << 7, 3000000, 7, 9, 3000000;
  EXPECT_EQ(CompactLabels(labels), 3);
  EXPECT_EQ(labels, (Labels(5) << 0, 1, 0, 2, 1).finished());
}
