#include "vtkAnimSegPoseSeries.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include "animseg/DeformationGradient.h"
#include "animseg/Threads.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <mutex>
#include <sstream>
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkAnimSegPoseSeries);

namespace
{
/// Leaves of the tree in depth-first order, with their block names.
struct Leaf
{
  vtkDataObject* Data;
  std::string Name;
};

std::vector<Leaf> CollectLeaves(vtkDataObject* series)
{
  std::vector<Leaf> leaves;
  auto* tree = vtkDataObjectTree::SafeDownCast(series);
  if (!tree)
  {
    return leaves;
  }
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(tree->NewTreeIterator());
  it->VisitOnlyLeavesOn();
  it->SkipEmptyNodesOn();
  it->TraverseSubTreeOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    Leaf leaf{ it->GetCurrentDataObject(), std::string() };
    if (it->HasCurrentMetaData() && it->GetCurrentMetaData()->Has(vtkCompositeDataSet::NAME()))
    {
      leaf.Name = it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME());
    }
    leaves.push_back(leaf);
  }
  return leaves;
}

/// True when every cell of `pose` is a triangle; `badCell` is the first offender.
bool AllTriangles(vtkPolyData* pose, vtkIdType& badCell)
{
  const vtkIdType nonPolys =
    pose->GetNumberOfVerts() + pose->GetNumberOfLines() + pose->GetNumberOfStrips();
  if (nonPolys > 0)
  {
    badCell = 0;
    return false;
  }
  // Straight through the offsets array (this runs on every pose of every stage's input).
  vtkCellArray* polys = pose->GetPolys();
  const vtkIdType cells = polys->GetNumberOfCells();
  auto firstNonTriangle = [cells](const auto* offsets) {
    for (vtkIdType c = 0; c < cells; ++c)
    {
      if (offsets[c + 1] - offsets[c] != 3)
      {
        return c;
      }
    }
    return vtkIdType(-1);
  };
  badCell = polys->IsStorage64Bit() ? firstNonTriangle(polys->GetOffsetsArray64()->GetPointer(0))
                                    : firstNonTriangle(polys->GetOffsetsArray32()->GetPointer(0));
  return badCell < 0;
}

/// True when the triangles of `a` and `b` are identical (same ids, same order).
bool SameTriangles(vtkPolyData* a, vtkPolyData* b)
{
  vtkCellArray* ca = a->GetPolys();
  vtkCellArray* cb = b->GetPolys();
  if (ca == cb)
  {
    return true;
  }
  if (ca->GetNumberOfCells() != cb->GetNumberOfCells() ||
    a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return false;
  }
  vtkDataArray* connA = ca->GetConnectivityArray();
  vtkDataArray* connB = cb->GetConnectivityArray();
  if (connA->GetNumberOfValues() != connB->GetNumberOfValues())
  {
    return false;
  }
  const vtkIdType n = connA->GetNumberOfValues();
  // The same storage (the usual case): the raw ids; otherwise value by value.
  if (ca->IsStorage64Bit() && cb->IsStorage64Bit())
  {
    const vtkTypeInt64* ids = ca->GetConnectivityArray64()->GetPointer(0);
    return std::equal(ids, ids + n, cb->GetConnectivityArray64()->GetPointer(0));
  }
  if (!ca->IsStorage64Bit() && !cb->IsStorage64Bit())
  {
    const vtkTypeInt32* ids = ca->GetConnectivityArray32()->GetPointer(0);
    return std::equal(ids, ids + n, cb->GetConnectivityArray32()->GetPointer(0));
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (connA->GetComponent(i, 0) != connB->GetComponent(i, 0))
    {
      return false;
    }
  }
  return true;
}

/// True when the triangle (a, b, c) has zero area, by the kernels' test (animseg::HasZeroArea).
template <class Coordinate>
bool HasZeroArea(const Coordinate* a, const Coordinate* b, const Coordinate* c)
{
  const Eigen::Vector3d p(a[0], a[1], a[2]);
  return animseg::HasZeroArea(
    Eigen::Vector3d(b[0], b[1], b[2]) - p, Eigen::Vector3d(c[0], c[1], c[2]) - p);
}

/// Geometry checks of one pose: finite coordinates and no zero-area triangle (HasZeroArea). The
/// triangles' ids are in range (CheckStructure ran first). Reads the coordinate and connectivity
/// arrays directly (this runs on every pose of every stage's input).
template <class Coordinate, class Index>
std::string CheckGeometryOf(const Coordinate* xyz, vtkIdType numberOfPoints, const Index* triangles,
  vtkIdType numberOfTriangles, const std::string& name)
{
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    const Coordinate* p = xyz + 3 * i;
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream msg;
      msg << name << ": vertex " << i << " has a non-finite coordinate (" << p[0] << ", " << p[1]
          << ", " << p[2] << ")";
      return msg.str();
    }
  }
  for (vtkIdType cell = 0; cell < numberOfTriangles; ++cell)
  {
    const Index* ids = triangles + 3 * cell;
    if (HasZeroArea(xyz + 3 * ids[0], xyz + 3 * ids[1], xyz + 3 * ids[2]))
    {
      std::ostringstream msg;
      msg << name << ": triangle " << cell << " (vertices " << ids[0] << ", " << ids[1] << ", "
          << ids[2] << ") has zero area";
      return msg.str();
    }
  }
  return std::string();
}

template <class Coordinate>
std::string CheckGeometryWith(const Coordinate* xyz, vtkPolyData* pose, const std::string& name)
{
  vtkCellArray* polys = pose->GetPolys();
  const vtkIdType points = pose->GetNumberOfPoints();
  const vtkIdType triangles = polys->GetNumberOfCells();
  if (polys->IsStorage64Bit())
  {
    return CheckGeometryOf(
      xyz, points, polys->GetConnectivityArray64()->GetPointer(0), triangles, name);
  }
  return CheckGeometryOf(xyz, points, polys->GetConnectivityArray32()->GetPointer(0), triangles, name);
}

std::string CheckGeometryOfPose(vtkPolyData* pose, const std::string& name)
{
  vtkDataArray* data = pose->GetPoints()->GetData();
  if (auto* f = vtkFloatArray::SafeDownCast(data))
  {
    return CheckGeometryWith(f->GetPointer(0), pose, name);
  }
  if (auto* d = vtkDoubleArray::SafeDownCast(data))
  {
    return CheckGeometryWith(d->GetPointer(0), pose, name);
  }
  // Other storage: convert once.
  vtkNew<vtkDoubleArray> converted;
  converted->DeepCopy(data);
  return CheckGeometryWith(converted->GetPointer(0), pose, name);
}

/// The point and triangle arrays whose geometry passed, with their modification times: the
/// stages of a pipeline pass the same arrays on (shallow copies), so each pose's geometry is
/// checked once rather than once per stage. A modified or new array has a newer time, so an
/// entry never vouches for other data; the oldest entries are dropped beyond a bound.
class CheckedGeometry
{
public:
  static bool Contains(vtkPolyData* pose)
  {
    const Key key = KeyOf(pose);
    std::lock_guard<std::mutex> lock(Mutex());
    const std::deque<Key>& keys = Keys();
    return std::find(keys.begin(), keys.end(), key) != keys.end();
  }

  static void Insert(vtkPolyData* pose)
  {
    std::lock_guard<std::mutex> lock(Mutex());
    std::deque<Key>& keys = Keys();
    keys.push_back(KeyOf(pose));
    if (keys.size() > 4096)
    {
      keys.pop_front();
    }
  }

private:
  using Key = std::tuple<vtkPoints*, vtkMTimeType, vtkCellArray*, vtkMTimeType>;
  static Key KeyOf(vtkPolyData* pose)
  {
    vtkPoints* points = pose->GetPoints(); // its time includes its data array's
    vtkCellArray* polys = pose->GetPolys();
    const vtkMTimeType cellsTime = std::max({ polys->GetMTime(),
      polys->GetConnectivityArray()->GetMTime(), polys->GetOffsetsArray()->GetMTime() });
    return Key(points, points->GetMTime(), polys, cellsTime);
  }
  static std::mutex& Mutex()
  {
    static std::mutex mutex;
    return mutex;
  }
  static std::deque<Key>& Keys()
  {
    static std::deque<Key> keys;
    return keys;
  }
};

std::string CheckGeometry(vtkPolyData* pose, const std::string& name)
{
  if (CheckedGeometry::Contains(pose))
  {
    return std::string();
  }
  std::string fault = CheckGeometryOfPose(pose, name);
  if (fault.empty())
  {
    CheckedGeometry::Insert(pose);
  }
  return fault;
}

/// The first vertex that no triangle uses, or -1.
vtkIdType FirstUnusedVertex(vtkPolyData* pose)
{
  std::vector<char> used(static_cast<size_t>(pose->GetNumberOfPoints()), 0);
  vtkDataArray* conn = pose->GetPolys()->GetConnectivityArray();
  const vtkIdType n = conn->GetNumberOfValues();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const auto id = static_cast<vtkIdType>(conn->GetComponent(i, 0));
    if (id >= 0 && id < static_cast<vtkIdType>(used.size()))
    {
      used[static_cast<size_t>(id)] = 1;
    }
  }
  for (size_t v = 0; v < used.size(); ++v)
  {
    if (!used[v])
    {
      return static_cast<vtkIdType>(v);
    }
  }
  return -1;
}

/// True when the offsets of the triangle array of `pose` (all of them triangles, see
/// AllTriangles) describe its connectivity array: they start at 0 and it holds 3 ids per triangle.
bool OffsetsMatchConnectivity(vtkPolyData* pose)
{
  vtkCellArray* polys = pose->GetPolys();
  return polys->GetOffsetsArray()->GetComponent(0, 0) == 0.0 &&
    polys->GetNumberOfConnectivityIds() == 3 * polys->GetNumberOfCells();
}

/// "" when every point id of the triangles of `pose` is in [0, number of points), else the fault.
/// Everything after the structural checks (the geometry checks, every kernel) reads coordinates
/// by these ids.
std::string CheckTriangleIds(vtkPolyData* pose, const std::string& name)
{
  vtkCellArray* polys = pose->GetPolys();
  const vtkIdType triangles = polys->GetNumberOfCells();
  const vtkIdType points = pose->GetNumberOfPoints();
  auto firstOutOfRange = [points, triangles](const auto* ids) {
    for (vtkIdType i = 0; i < 3 * triangles; ++i)
    {
      if (ids[i] < 0 || ids[i] >= points)
      {
        return i;
      }
    }
    return vtkIdType(-1);
  };
  const vtkIdType bad = polys->IsStorage64Bit()
    ? firstOutOfRange(polys->GetConnectivityArray64()->GetPointer(0))
    : firstOutOfRange(polys->GetConnectivityArray32()->GetPointer(0));
  if (bad < 0)
  {
    return std::string();
  }
  vtkDataArray* ids = polys->GetConnectivityArray();
  const vtkIdType cell = bad / 3;
  std::ostringstream msg;
  msg << name << ": triangle " << cell << " (vertices " << ids->GetComponent(3 * cell, 0) << ", "
      << ids->GetComponent(3 * cell + 1, 0) << ", " << ids->GetComponent(3 * cell + 2, 0)
      << ") refers to vertex " << ids->GetComponent(bad, 0) << ", but the pose has " << points
      << " vertices (ids 0 to " << points - 1 << ")";
  return msg.str();
}

/// The structural checks of `pose` (named `name`) against `reference` (named `referenceName`;
/// null for the first pose, whose triangle ids are then checked: the other poses and the rest
/// pose must have its point count and triangles, so their ids are in range too).
std::string CheckStructure(vtkPolyData* pose, vtkPolyData* reference, const std::string& name,
  const std::string& referenceName)
{
  const vtkIdType points = pose->GetNumberOfPoints();
  if (points == 0 || !pose->GetPoints())
  {
    return name + " has no points";
  }
  if (reference && points != reference->GetNumberOfPoints())
  {
    std::ostringstream msg;
    msg << name << " has " << points << " points, " << referenceName << " has "
        << reference->GetNumberOfPoints();
    return msg.str();
  }
  vtkIdType badCell = -1;
  if (!AllTriangles(pose, badCell))
  {
    std::ostringstream msg;
    msg << name << ": cell " << badCell
        << " is not a triangle (AnimSeg needs a triangle mesh; triangulate it first, e.g. "
           "with vtkTriangleFilter)";
    return msg.str();
  }
  if (pose->GetNumberOfPolys() < 1)
  {
    return name + " has no triangles";
  }
  if (!OffsetsMatchConnectivity(pose))
  {
    return name + ": malformed triangle array (its offsets do not match its connectivity)";
  }
  if (!reference)
  {
    return CheckTriangleIds(pose, name);
  }
  if (!SameTriangles(pose, reference))
  {
    return name + ": connectivity differs from " + referenceName +
      " (every pose must have the same triangles in the same order)";
  }
  return std::string();
}
} // namespace

//------------------------------------------------------------------------------
void vtkAnimSegPoseSeries::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
std::vector<vtkPolyData*> vtkAnimSegPoseSeries::CollectPoses(vtkDataObject* series)
{
  std::vector<vtkPolyData*> poses;
  for (const Leaf& leaf : CollectLeaves(series))
  {
    poses.push_back(vtkPolyData::SafeDownCast(leaf.Data));
  }
  return poses;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkAnimSegPoseSeries::GetModificationTime(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* rest)
{
  vtkMTimeType time = rest ? rest->GetMTime() : 0;
  for (vtkPolyData* pose : poses)
  {
    if (pose)
    {
      time = std::max(time, pose->GetMTime());
    }
  }
  return time;
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseSeries::GetNumberOfPoses(vtkDataObject* series)
{
  return static_cast<int>(CollectLeaves(series).size());
}

//------------------------------------------------------------------------------
vtkPolyData* vtkAnimSegPoseSeries::GetPose(vtkDataObject* series, int index)
{
  const std::vector<Leaf> leaves = CollectLeaves(series);
  if (index < 0 || index >= static_cast<int>(leaves.size()))
  {
    return nullptr;
  }
  return vtkPolyData::SafeDownCast(leaves[static_cast<size_t>(index)].Data);
}

//------------------------------------------------------------------------------
std::string vtkAnimSegPoseSeries::DescribePose(vtkPolyData* pose, int index)
{
  std::ostringstream name;
  if (index < 0)
  {
    name << "rest pose";
  }
  else
  {
    name << "pose " << index;
  }
  const std::string file = pose ? GetPoseFileName(pose) : std::string();
  if (!file.empty())
  {
    name << " ('" << file << "')";
  }
  return name.str();
}

namespace
{
/// The checks of Validate on the tree itself: `poses` receives its leaves, all vtkPolyData.
std::string CollectPosesToCheck(
  vtkDataObject* series, int minimumPoses, std::vector<vtkPolyData*>& poses)
{
  if (!series)
  {
    return "no pose series given";
  }
  if (!vtkDataObjectTree::SafeDownCast(series))
  {
    return std::string("a pose series must be a vtkMultiBlockDataSet or a "
                       "vtkPartitionedDataSetCollection of vtkPolyData poses, got a ") +
      series->GetClassName();
  }
  const std::vector<Leaf> leaves = CollectLeaves(series);
  if (leaves.empty())
  {
    return "the pose series is empty (no poses)";
  }
  if (static_cast<int>(leaves.size()) < minimumPoses)
  {
    std::ostringstream msg;
    msg << "the pose series has " << leaves.size() << " pose" << (leaves.size() == 1 ? "" : "s")
        << ", this stage needs at least " << minimumPoses;
    return msg.str();
  }
  for (size_t i = 0; i < leaves.size(); ++i)
  {
    auto* pose = vtkPolyData::SafeDownCast(leaves[i].Data);
    if (!pose)
    {
      std::ostringstream msg;
      msg << "pose " << i;
      if (!leaves[i].Name.empty())
      {
        msg << " ('" << leaves[i].Name << "')";
      }
      msg << " is a " << leaves[i].Data->GetClassName() << ", not a vtkPolyData";
      return msg.str();
    }
    poses.push_back(pose);
  }
  return std::string();
}

/// The checks of Validate on the poses (named from "pose `firstIndex`" on) and `rest`.
std::string CheckPoses(
  const std::vector<vtkPolyData*>& poses, int firstIndex, vtkPolyData* rest, bool checkGeometry)
{
  vtkPolyData* reference = poses[0];
  const std::string referenceName = "pose " + std::to_string(firstIndex);
  const int count = static_cast<int>(poses.size());
  std::vector<std::string> names(poses.size()), faults(poses.size());
  for (int i = 0; i < count; ++i)
  {
    names[i] = vtkAnimSegPoseSeries::DescribePose(poses[i], firstIndex + i);
    faults[i] = CheckStructure(poses[i], i == 0 ? nullptr : reference, names[i], referenceName);
    if (!faults[i].empty())
    {
      return faults[i];
    }
  }
  // The rest pose before the poses' geometry: whatever the stage (with or without geometry
  // checks) and whether the poses come all at once or one by one, a fault of the rest pose is
  // the one reported.
  if (rest)
  {
    const std::string name = vtkAnimSegPoseSeries::DescribePose(rest, -1);
    std::string fault = CheckStructure(rest, reference, name, referenceName);
    if (fault.empty())
    {
      fault = CheckGeometry(rest, name);
    }
    if (!fault.empty())
    {
      return fault;
    }
  }
  if (checkGeometry)
  {
    // Poses are independent: check them in parallel, report the first fault in pose order.
#pragma omp parallel for schedule(dynamic) num_threads(animseg::ResolveThreadCount(0))
    for (int i = 0; i < count; ++i)
    {
      faults[i] = CheckGeometry(poses[i], names[i]);
    }
    for (const std::string& fault : faults)
    {
      if (!fault.empty())
      {
        return fault;
      }
    }
  }
  const vtkIdType unused = FirstUnusedVertex(reference);
  if (unused >= 0)
  {
    std::ostringstream msg;
    msg << names[0] << ": vertex " << unused
        << " is used by no triangle (remove unused vertices, e.g. with vtkCleanPolyData)";
    return msg.str();
  }
  return std::string();
}
} // namespace

//------------------------------------------------------------------------------
std::string vtkAnimSegPoseSeries::Validate(
  vtkDataObject* series, vtkPolyData* rest, int minimumPoses, bool checkGeometry)
{
  std::vector<vtkPolyData*> poses;
  const std::string fault = CollectPosesToCheck(series, minimumPoses, poses);
  return fault.empty() ? CheckPoses(poses, 0, rest, checkGeometry) : fault;
}

//------------------------------------------------------------------------------
std::string vtkAnimSegPoseSeries::ValidateStreamedPose(
  vtkDataObject* series, vtkPolyData* rest, int index)
{
  std::vector<vtkPolyData*> poses;
  std::string fault = CollectPosesToCheck(series, 1, poses);
  if (fault.empty() && poses.size() != 1)
  {
    fault = "pose " + std::to_string(index) + ": the input gave " + std::to_string(poses.size()) +
      " poses for one requested time (is it a streaming producer?)";
  }
  return fault.empty() ? CheckPoses(poses, index, rest, true) : fault;
}

//------------------------------------------------------------------------------
vtkMultiBlockDataSet* vtkAnimSegPoseSeries::CopySeries(vtkDataObject* series)
{
  auto* output = vtkMultiBlockDataSet::New();
  const std::vector<Leaf> leaves = CollectLeaves(series);
  output->SetNumberOfBlocks(static_cast<unsigned int>(leaves.size()));
  for (size_t i = 0; i < leaves.size(); ++i)
  {
    vtkSmartPointer<vtkDataObject> copy;
    copy.TakeReference(leaves[i].Data->NewInstance());
    copy->ShallowCopy(leaves[i].Data);
    const auto block = static_cast<unsigned int>(i);
    output->SetBlock(block, copy);
    if (!leaves[i].Name.empty())
    {
      output->GetMetaData(block)->Set(vtkCompositeDataSet::NAME(), leaves[i].Name.c_str());
    }
  }
  return output;
}

//------------------------------------------------------------------------------
double vtkAnimSegPoseSeries::GetPoseTime(vtkPolyData* pose, double fallback)
{
  vtkFieldData* fd = pose ? pose->GetFieldData() : nullptr;
  vtkDataArray* time = fd ? fd->GetArray(TimeArrayName()) : nullptr;
  if (!time || time->GetNumberOfTuples() < 1)
  {
    return fallback;
  }
  return time->GetComponent(0, 0);
}

//------------------------------------------------------------------------------
void vtkAnimSegPoseSeries::SetPoseTime(vtkPolyData* pose, double time)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(TimeArrayName());
  array->InsertNextValue(time);
  pose->GetFieldData()->AddArray(array);
}

//------------------------------------------------------------------------------
std::string vtkAnimSegPoseSeries::GetPoseFileName(vtkPolyData* pose)
{
  vtkFieldData* fd = pose ? pose->GetFieldData() : nullptr;
  auto* names = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(FileNameArrayName())) : nullptr;
  if (!names || names->GetNumberOfValues() < 1)
  {
    return std::string();
  }
  return names->GetValue(0);
}

//------------------------------------------------------------------------------
void vtkAnimSegPoseSeries::SetPoseFileName(vtkPolyData* pose, const std::string& fileName)
{
  vtkNew<vtkStringArray> array;
  array->SetName(FileNameArrayName());
  array->InsertNextValue(fileName);
  pose->GetFieldData()->AddArray(array);
}
