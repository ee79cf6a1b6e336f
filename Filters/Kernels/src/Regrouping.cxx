#include "animseg/Regrouping.h"

#include "SegmentUnits.h"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <utility>

namespace animseg
{
namespace
{
/// A split of a set of units into two connected parts; Delta = R(First) + R(Second) − R(set).
struct Split
{
  double Delta = std::numeric_limits<double>::infinity();
  std::vector<int> First, Second;
};

class Regrouper
{
public:
  Regrouper(const VertexAdjacency& units, const std::vector<AffineFitStatistics>& statistics,
    const RegroupingParameters& parameters, std::vector<int>& groupOf, int groups)
    : Units(units)
    , UnitStatistics(statistics)
    , Parameters(parameters)
    , GroupOf(groupOf)
    , Members(static_cast<size_t>(groups))
    , Statistics(static_cast<size_t>(groups))
    , Cost(static_cast<size_t>(groups), 0.0)
    , Version(static_cast<size_t>(groups), 0)
    , Splits(static_cast<size_t>(groups))
    , SplitVersion(static_cast<size_t>(groups), -1)
    , Mark(statistics.size(), 0)
  {
    for (size_t s = 0; s < groupOf.size(); ++s)
    {
      this->Members[groupOf[s]].push_back(static_cast<int>(s));
    }
    for (int g = 0; g < groups; ++g)
    {
      this->Refresh(g);
    }
  }

  /// The first group that is not connected, or −1.
  int FirstDisconnectedGroup();
  double Total() const;
  int Run(int maximumMoves);

private:
  bool Connected(const std::vector<int>& set);
  AffineFitStatistics Sum(const std::vector<int>& set) const;
  Split BestSplit(const std::vector<int>& set, double cost);
  void Refresh(int group);
  void Assign(int group, std::vector<int> members);
  std::vector<std::pair<int, int>> AdjacentGroups() const;

  struct PairEntry
  {
    int VersionA = -1, VersionB = -1;
    double MergeDelta = 0.0; ///< R(A ∪ B) − R(A) − R(B)
    Split Repartition;       ///< the best split of A ∪ B, Delta against R(A) + R(B)
  };

  const VertexAdjacency& Units;
  const std::vector<AffineFitStatistics>& UnitStatistics;
  const RegroupingParameters& Parameters;
  std::vector<int>& GroupOf;
  std::vector<std::vector<int>> Members; ///< per group, ascending
  std::vector<AffineFitStatistics> Statistics;
  std::vector<double> Cost;
  std::vector<int> Version; ///< per group, raised at each change (the caches' keys)
  std::vector<Split> Splits; ///< per group, its best split (valid at SplitVersion)
  std::vector<int> SplitVersion;
  std::map<std::pair<int, int>, PairEntry> Pairs;
  std::vector<int> Mark; ///< Connected's scratch, per unit
  int Stamp = 0;
  std::vector<int> Queue;
};

AffineFitStatistics Regrouper::Sum(const std::vector<int>& set) const
{
  AffineFitStatistics total(this->UnitStatistics.front().NumberOfFrames());
  for (const int unit : set)
  {
    total.Merge(this->UnitStatistics[unit]);
  }
  return total;
}

bool Regrouper::Connected(const std::vector<int>& set)
{
  if (set.empty())
  {
    return false;
  }
  this->Stamp += 2; // Stamp: in the set, Stamp + 1: reached
  for (const int unit : set)
  {
    this->Mark[unit] = this->Stamp;
  }
  this->Queue.assign(1, set.front());
  this->Mark[set.front()] = this->Stamp + 1;
  for (size_t head = 0; head < this->Queue.size(); ++head)
  {
    const int unit = this->Queue[head];
    for (const int* it = this->Units.Begin(unit); it != this->Units.End(unit); ++it)
    {
      if (this->Mark[*it] == this->Stamp)
      {
        this->Mark[*it] = this->Stamp + 1;
        this->Queue.push_back(*it);
      }
    }
  }
  return this->Queue.size() == set.size();
}

int Regrouper::FirstDisconnectedGroup()
{
  for (size_t g = 0; g < this->Members.size(); ++g)
  {
    if (!this->Connected(this->Members[g]))
    {
      return static_cast<int>(g);
    }
  }
  return -1;
}

Split Regrouper::BestSplit(const std::vector<int>& set, double cost)
{
  Split best;
  const int k = static_cast<int>(set.size());
  if (k < 2)
  {
    return best;
  }
  std::vector<int> first, second;
  auto consider = [&]() {
    if (!this->Connected(first) || !this->Connected(second))
    {
      return;
    }
    const double delta = this->Sum(first).Residual() + this->Sum(second).Residual() - cost;
    if (delta < best.Delta)
    {
      best.Delta = delta;
      best.First = first;
      best.Second = second;
    }
  };
  if (k <= this->Parameters.MaximumEnumeratedUnits)
  {
    // The last unit always in the second part: each bipartition once.
    for (unsigned mask = 1; mask < (1u << (k - 1)); ++mask)
    {
      first.clear();
      second.clear();
      for (int i = 0; i < k; ++i)
      {
        ((mask >> i) & 1u ? first : second).push_back(set[i]);
      }
      consider();
    }
    return best;
  }
  for (int i = 0; i < k; ++i)
  {
    first.assign(1, set[i]);
    second.clear();
    for (int j = 0; j < k; ++j)
    {
      if (j != i)
      {
        second.push_back(set[j]);
      }
    }
    consider();
  }
  return best;
}

void Regrouper::Refresh(int group)
{
  this->Statistics[group] = this->Sum(this->Members[group]);
  this->Cost[group] = this->Statistics[group].Residual();
  ++this->Version[group];
}

void Regrouper::Assign(int group, std::vector<int> members)
{
  std::sort(members.begin(), members.end());
  for (const int unit : members)
  {
    this->GroupOf[unit] = group;
  }
  this->Members[group] = std::move(members);
  this->Refresh(group);
}

double Regrouper::Total() const
{
  double total = 0.0;
  for (const double cost : this->Cost)
  {
    total += cost;
  }
  return total;
}

std::vector<std::pair<int, int>> Regrouper::AdjacentGroups() const
{
  std::vector<std::pair<int, int>> pairs;
  for (int unit = 0; unit < this->Units.NumberOfVertices(); ++unit)
  {
    for (const int* it = this->Units.Begin(unit); it != this->Units.End(unit); ++it)
    {
      const int a = this->GroupOf[unit], b = this->GroupOf[*it];
      if (a < b)
      {
        pairs.emplace_back(a, b);
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

int Regrouper::Run(int maximumMoves)
{
  const int groups = static_cast<int>(this->Members.size());
  int moves = 0;
  while (moves < maximumMoves)
  {
    // The best split of every group that changed since its split was found.
    for (int g = 0; g < groups; ++g)
    {
      if (this->SplitVersion[g] != this->Version[g])
      {
        this->Splits[g] = this->BestSplit(this->Members[g], this->Cost[g]);
        this->SplitVersion[g] = this->Version[g];
      }
    }
    // The three groups of lowest split deltas (ties: the smaller id): at least one of them is
    // outside any pair.
    std::vector<int> bestSplits(static_cast<size_t>(groups));
    std::iota(bestSplits.begin(), bestSplits.end(), 0);
    const int kept = std::min(groups, 3);
    std::partial_sort(bestSplits.begin(), bestSplits.begin() + kept, bestSplits.end(),
      [this](int x, int y) {
        return this->Splits[x].Delta < this->Splits[y].Delta ||
          (this->Splits[x].Delta == this->Splits[y].Delta && x < y);
      });
    bestSplits.resize(static_cast<size_t>(kept));
    double bestDelta = -this->Parameters.RelativeImprovement * this->Total();
    enum class Move
    {
      None,
      Repartition,
      MergeAndSplit
    } move = Move::None;
    int moveA = -1, moveB = -1, moveC = -1;
    for (const auto& [a, b] : this->AdjacentGroups())
    {
      PairEntry& entry = this->Pairs[{ a, b }];
      if (entry.VersionA != this->Version[a] || entry.VersionB != this->Version[b])
      {
        entry.VersionA = this->Version[a];
        entry.VersionB = this->Version[b];
        const double both = this->Cost[a] + this->Cost[b];
        entry.MergeDelta =
          AffineFitStatistics::MergedResidual(this->Statistics[a], this->Statistics[b]) - both;
        std::vector<int> united = this->Members[a];
        united.insert(united.end(), this->Members[b].begin(), this->Members[b].end());
        std::sort(united.begin(), united.end());
        entry.Repartition = this->BestSplit(united, both);
      }
      if (entry.Repartition.Delta < bestDelta)
      {
        bestDelta = entry.Repartition.Delta;
        move = Move::Repartition;
        moveA = a;
        moveB = b;
      }
      for (const int c : bestSplits)
      {
        if (c != a && c != b)
        {
          const double delta = entry.MergeDelta + this->Splits[c].Delta;
          if (delta < bestDelta)
          {
            bestDelta = delta;
            move = Move::MergeAndSplit;
            moveA = a;
            moveB = b;
            moveC = c;
          }
          break; // the best split outside {a, b}
        }
      }
    }
    if (move == Move::None)
    {
      break;
    }
    if (move == Move::Repartition)
    {
      const Split split = this->Pairs[{ moveA, moveB }].Repartition;
      this->Assign(moveA, split.First);
      this->Assign(moveB, split.Second);
    }
    else
    {
      std::vector<int> united = this->Members[moveA];
      united.insert(united.end(), this->Members[moveB].begin(), this->Members[moveB].end());
      const Split split = this->Splits[moveC];
      this->Assign(moveA, std::move(united));
      this->Assign(moveB, split.First);
      this->Assign(moveC, split.Second);
    }
    ++moves;
  }
  return moves;
}
} // namespace

Status RegroupSegments(const VertexAdjacency& adjacency, const Labels& segments,
  const std::vector<AffineFitStatistics>& statistics, const RegroupingParameters& parameters,
  std::vector<int>& groupOf, RegroupingResult& result)
{
  result = RegroupingResult();
  const int count = static_cast<int>(statistics.size());
  Status status = CheckSegmentUnits(adjacency, segments, statistics);
  if (!status)
  {
    return status;
  }
  if (groupOf.size() != statistics.size())
  {
    return Status::Error("regrouping needs one group per segment, got " +
      std::to_string(groupOf.size()) + " groups for " + std::to_string(count) + " segments");
  }
  if (parameters.MaximumEnumeratedUnits < 1 || parameters.MaximumEnumeratedUnits > 20 ||
    !(parameters.RelativeImprovement >= 0.0) || parameters.MaximumMoves < 0)
  {
    return Status::Error("regrouping parameters out of range: MaximumEnumeratedUnits must be "
                         "in [1, 20], RelativeImprovement and MaximumMoves non-negative");
  }
  const int groups = *std::max_element(groupOf.begin(), groupOf.end()) + 1;
  std::vector<char> used(static_cast<size_t>(std::max(groups, 0)), 0);
  for (int s = 0; s < count; ++s)
  {
    if (groupOf[s] < 0)
    {
      return Status::Error(
        "segment " + std::to_string(s) + " has a negative group " + std::to_string(groupOf[s]));
    }
    used[groupOf[s]] = 1;
  }
  for (int g = 0; g < groups; ++g)
  {
    if (!used[g])
    {
      return Status::Error("group " + std::to_string(g) + " has no segment");
    }
  }
  const VertexAdjacency units = BuildSegmentAdjacency(adjacency, segments, count);
  Regrouper regrouper(units, statistics, parameters, groupOf, groups);
  const int disconnected = regrouper.FirstDisconnectedGroup();
  if (disconnected >= 0)
  {
    return Status::Error("group " + std::to_string(disconnected) + " is not connected");
  }
  result.InitialError = regrouper.Total();
  result.Moves = regrouper.Run(parameters.MaximumMoves > 0 ? parameters.MaximumMoves : 4 * count);
  result.FinalError = regrouper.Total();
  return Status::Ok();
}
} // namespace animseg
