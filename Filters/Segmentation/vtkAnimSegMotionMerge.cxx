#include "vtkAnimSegMotionMerge.h"

#include "AnimSegLabelArrays.h"
#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/MethodSettings.h"
#include "animseg/MotionMerge.h"
#include "animseg/Trajectories.h"

#include <iterator>
#include <map>
#include <string>
#include <tuple>
#include <utility>

vtkStandardNewMacro(vtkAnimSegMotionMerge);

namespace
{
/// The series' trajectories, stored once per execution (in the points' own precision) when
/// first needed.
class SeriesTrajectories
{
public:
  SeriesTrajectories(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, int threads)
    : Poses(poses)
    , Rest(rest)
    , Threads(threads)
  {
  }
  /// The trajectories, stored on the first call.
  animseg::Status Get(const animseg::Trajectories*& trajectories)
  {
    if (!this->Stored)
    {
      const animseg::Status status =
        vtkAnimSegEigen::ToTrajectories(this->Rest, this->Poses, this->Motion, this->Threads);
      if (!status)
      {
        return status;
      }
      this->Stored = true;
    }
    trajectories = &this->Motion;
    return animseg::Status::Ok();
  }

private:
  const std::vector<vtkPolyData*>& Poses;
  vtkPolyData* Rest;
  int Threads;
  animseg::Trajectories Motion;
  bool Stored = false;
};

/// What one execution asks for.
struct MergeRequest
{
  animseg::MethodStages Stages;
  animseg::Labels Initial; ///< the initial segmentation (single vertices: SingleVertexLabels)
  bool Refine = false;     ///< refinement on and not a preview
  int Threads = 1;
};

/// What the merge trees are built from: they are reused while it does not change.
struct TreeSource
{
  vtkMTimeType InputTime = 0;
  const vtkPolyData* Rest = nullptr;
  int NumberOfPoses = 0;
  bool FromVertices = false;
  animseg::Labels Initial;
  std::vector<animseg::MotionMergeCost> Costs;
  bool WithVertexTrees = false;

  bool operator==(const TreeSource& other) const
  {
    return std::tie(this->InputTime, this->Rest, this->NumberOfPoses, this->FromVertices,
             this->Costs, this->WithVertexTrees) == std::tie(other.InputTime, other.Rest,
                                                      other.NumberOfPoses, other.FromVertices,
                                                      other.Costs, other.WithVertexTrees) &&
      this->Initial.size() == other.Initial.size() && this->Initial == other.Initial;
  }
};
} // namespace

struct vtkAnimSegMotionMerge::vtkInternals
{
  bool Valid = false;
  TreeSource Source;
  /// The trees, initial-major (animseg::MethodStages::InitialSegmentations, each with every merge
  /// cost in order). Trees.front() is the one a plain cut uses.
  std::vector<animseg::MotionMergeTree> Trees;

  /// A refined result of the cached trees, remembered so that returning to a count already
  /// visited (a viewer's slider going back and forth) costs a copy, not a refinement. Cleared
  /// with the trees; the count and the refinement's parameters are the key.
  using RefinedKey = std::tuple<int, int, double, double, bool, bool, double>;
  struct RefinedResult
  {
    animseg::Labels Labels;
    animseg::MotionMergeRefineResult Result; ///< its error and the variant it came from
  };
  std::map<RefinedKey, RefinedResult> Refined;
  /// Bound on the remembered results (each holds #V labels).
  static constexpr size_t MaximumRefinedResults = 64;

  /// Builds the trees of `source` (and, with refinement, the refined result of `request` with
  /// them, overlapped: `refined` tells).
  animseg::Status BuildTrees(const TreeSource& source, const MergeRequest& request,
    SeriesTrajectories& motion, const animseg::Triangles& triangles, animseg::Labels& labels,
    animseg::MotionMergeRefineResult& result, bool& refined);
  /// The result of `request` from the cached trees: remembered (`remembered` tells), refined, or
  /// their cut.
  animseg::Status CutTrees(const MergeRequest& request, SeriesTrajectories& motion,
    const animseg::Triangles& triangles, animseg::Labels& labels,
    animseg::MotionMergeRefineResult& result, bool& remembered);
  /// Remembers a refined result of `request`.
  void Remember(const MergeRequest& request, const animseg::Labels& labels,
    const animseg::MotionMergeRefineResult& result);

  static RefinedKey KeyOf(const MergeRequest& request)
  {
    const animseg::MotionMergeRefineParameters& p = request.Stages.Refinement;
    return RefinedKey{ request.Stages.NumberOfSegments, p.RefinementIterations, p.TwoStageFactor,
      p.MultiLevelFactor, p.MultiLevelRigidTreesOnly, p.RegroupLastMerge,
      p.SpectralGroupingFactor };
  }
};

//------------------------------------------------------------------------------
animseg::Status vtkAnimSegMotionMerge::vtkInternals::BuildTrees(const TreeSource& source,
  const MergeRequest& request, SeriesTrajectories& motion, const animseg::Triangles& triangles,
  animseg::Labels& labels, animseg::MotionMergeRefineResult& result, bool& refined)
{
  this->Valid = false;
  this->Refined.clear();
  this->Trees.clear();
  const animseg::MethodStages& stages = request.Stages;
  const std::vector<animseg::Labels> initials =
    stages.InitialSegmentations(request.Initial, source.NumberOfPoses);
  const animseg::Trajectories* trajectories = nullptr;
  animseg::Status status = motion.Get(trajectories);
  refined = false;
  if (status && request.Refine)
  {
    // Trees and refinement overlapped: a tree's refinements start as soon as it is built.
    status = animseg::BuildTreesAndCutAndRefine(*trajectories, triangles, initials,
      stages.MergeCosts, stages.NumberOfSegments, stages.Refinement, this->Trees, labels, result,
      request.Threads);
    refined = static_cast<bool>(status);
  }
  for (size_t i = 0; i < initials.size() && status && !request.Refine; ++i)
  {
    std::vector<animseg::MotionMergeTree> trees;
    status = animseg::BuildMotionMergeTrees(
      *trajectories, triangles, initials[i], stages.MergeCosts, trees, request.Threads);
    std::move(trees.begin(), trees.end(), std::back_inserter(this->Trees));
  }
  if (status)
  {
    this->Valid = true;
    this->Source = source;
  }
  return status;
}

//------------------------------------------------------------------------------
animseg::Status vtkAnimSegMotionMerge::vtkInternals::CutTrees(const MergeRequest& request,
  SeriesTrajectories& motion, const animseg::Triangles& triangles, animseg::Labels& labels,
  animseg::MotionMergeRefineResult& result, bool& remembered)
{
  const int count = request.Stages.NumberOfSegments;
  remembered = false;
  if (!request.Refine)
  {
    // The first tree's cut, which reads no trajectories.
    animseg::MotionMergeRefineParameters cut = request.Stages.Refinement;
    cut.RefinementIterations = 0;
    return animseg::CutMergeTrees(this->Trees, animseg::Trajectories(), triangles, count, cut,
      labels, result, request.Threads);
  }
  const auto found = this->Refined.find(KeyOf(request));
  if (found != this->Refined.end())
  {
    remembered = true;
    labels = found->second.Labels;
    result = found->second.Result;
    return animseg::Status::Ok();
  }
  const animseg::Trajectories* trajectories = nullptr;
  animseg::Status status = motion.Get(trajectories);
  if (status)
  {
    status = animseg::CutMergeTrees(this->Trees, *trajectories, triangles, count,
      request.Stages.Refinement, labels, result, request.Threads);
  }
  if (status)
  {
    this->Remember(request, labels, result);
  }
  return status;
}

//------------------------------------------------------------------------------
void vtkAnimSegMotionMerge::vtkInternals::Remember(const MergeRequest& request,
  const animseg::Labels& labels, const animseg::MotionMergeRefineResult& result)
{
  if (this->Refined.size() >= MaximumRefinedResults)
  {
    this->Refined.clear();
  }
  this->Refined[KeyOf(request)] = { labels, result };
}

//------------------------------------------------------------------------------
vtkAnimSegMotionMerge::vtkAnimSegMotionMerge()
  : Internals(new vtkInternals)
{
  this->UseRestPosePort();
  this->SetInputArrayName("SegmentId");
  this->SetSegmentArrayName("SegmentId");
  const animseg::MethodSettings defaults;
  this->NumberOfSegments =
    defaults.NumberOfSegments.value_or(animseg::MethodSettings::DefaultNumberOfSegments);
  this->StartFromVertices = !defaults.UsePoseStage;
  this->NumberOfRefinementIterations = defaults.NumberOfRefinementIterations;
  this->VertexTreeMemoryLimit = defaults.VertexTreeMemoryLimit;
  this->AlternativeGroupings = defaults.AlternativeGroupings;
}

//------------------------------------------------------------------------------
vtkAnimSegMotionMerge::~vtkAnimSegMotionMerge()
{
  this->SetInputArrayName(nullptr);
  this->SetSegmentArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkAnimSegMotionMerge::GetNumberOfInitialSegments() const
{
  return this->Internals->Valid ? this->Internals->Trees.front().MaximumNumberOfSegments() : 0;
}

//------------------------------------------------------------------------------
int vtkAnimSegMotionMerge::GetMinimumNumberOfSegments() const
{
  return this->Internals->Valid ? this->Internals->Trees.front().MinimumNumberOfSegments() : 0;
}

//------------------------------------------------------------------------------
namespace
{
/// The initial segmentation: single vertices, or the array `name` of the first pose.
animseg::Status ReadInitialSegmentation(
  vtkPolyData* first, bool fromVertices, const char* name, animseg::Labels& initial)
{
  const vtkIdType n = first->GetNumberOfPoints();
  if (fromVertices)
  {
    initial = animseg::SingleVertexLabels(static_cast<int>(n));
    return animseg::Status::Ok();
  }
  vtkDataArray* array = name ? first->GetPointData()->GetArray(name) : nullptr;
  if (!array)
  {
    return animseg::Status::Error(std::string("the first pose has no point array '") +
      (name ? name : "") +
      "' with the initial segmentation (run the over-segmentation first, or turn "
      "StartFromVertices on)");
  }
  if (array->GetNumberOfTuples() != n)
  {
    return animseg::Status::Error("the initial segmentation '" + std::string(name) + "' has " +
      std::to_string(array->GetNumberOfTuples()) + " values but the poses have " +
      std::to_string(n) + " points");
  }
  std::string error;
  if (!AnimSegLabelArrays::ToLabels(array, first, 0, name, initial, error))
  {
    return animseg::Status::Error(error);
  }
  return animseg::Status::Ok();
}

/// The Default method's settings that this filter holds.
animseg::MethodSettings MergeSettings(
  int segments, bool fromVertices, int iterations, double limit, bool alternatives)
{
  animseg::MethodSettings settings;
  settings.Method = animseg::SegmentationMethod::Default;
  settings.NumberOfSegments = segments;
  settings.UsePoseStage = !fromVertices;
  settings.NumberOfRefinementIterations = iterations;
  settings.VertexTreeMemoryLimit = limit;
  settings.AlternativeGroupings = alternatives;
  return settings;
}

/// Adds a one-tuple field-data array.
template <typename Array, typename Value>
void AddFieldValue(vtkFieldData* fields, const char* name, Value value)
{
  vtkNew<Array> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fields->AddArray(array);
}

/// The segment array on every pose (one array object) and the field data of the result.
void WriteResult(vtkMultiBlockDataSet* output, const char* arrayName,
  const animseg::Labels& labels, int count, const animseg::MotionMergeRefineResult& result,
  bool refined)
{
  vtkSmartPointer<vtkIntArray> segments = vtkAnimSegEigen::ToIntArray(labels, arrayName);
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(output))
  {
    pose->GetPointData()->AddArray(segments);
  }
  vtkFieldData* fields = output->GetFieldData();
  AddFieldValue<vtkIntArray>(fields, "NumberOfSegments", count);
  AddFieldValue<vtkDoubleArray>(fields, "MotionMergeResidual", result.Error);
  if (refined)
  {
    // Which variant the refined result came from.
    AddFieldValue<vtkIntArray>(fields, "MotionMergeUsedTwoStage", result.UsedTwoStage ? 1 : 0);
    AddFieldValue<vtkIntArray>(
      fields, "MotionMergeUsedRegrouping", result.UsedRegrouping ? 1 : 0);
    AddFieldValue<vtkIntArray>(
      fields, "MotionMergeUsedSpectralGrouping", result.UsedSpectralGrouping ? 1 : 0);
  }
}
} // namespace

//------------------------------------------------------------------------------
int vtkAnimSegMotionMerge::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkMultiBlockDataSet* output)
{
  if (!this->SegmentArrayName || !*this->SegmentArrayName)
  {
    vtkErrorMacro(<< "SegmentArrayName is empty");
    return 0;
  }
  MergeRequest request;
  animseg::Status status = animseg::ResolveMethodSettings(
    MergeSettings(this->NumberOfSegments, this->StartFromVertices,
      this->NumberOfRefinementIterations, this->VertexTreeMemoryLimit,
      this->AlternativeGroupings),
    request.Stages);
  if (status)
  {
    status = ReadInitialSegmentation(
      poses[0], this->StartFromVertices, this->InputArrayName, request.Initial);
  }
  if (!status)
  {
    vtkErrorMacro(<< status.Message());
    return 0;
  }
  request.Refine = request.Stages.Refinement.RefinementIterations > 0 && !this->Preview;
  request.Threads = this->GetResolvedNumberOfThreads();
  const int n = static_cast<int>(request.Initial.size());
  const int k = static_cast<int>(poses.size());
  const TreeSource source{ vtkAnimSegPoseSeries::GetModificationTime(poses, rest), rest, k,
    this->StartFromVertices, request.Initial, request.Stages.MergeCosts,
    request.Stages.UsesVertexTrees(n, k) };
  SeriesTrajectories motion(poses, rest, request.Threads);
  const animseg::Triangles triangles = vtkAnimSegEigen::ToTriangles(poses[0]);
  animseg::Labels labels;
  animseg::MotionMergeRefineResult result;
  vtkInternals& cache = *this->Internals;
  bool refined = false; // by the tree build itself
  if (!cache.Valid || !(cache.Source == source))
  {
    status = cache.BuildTrees(source, request, motion, triangles, labels, result, refined);
    this->TreeBuildCount += status ? 1 : 0;
    if (refined)
    {
      cache.Remember(request, labels, result);
    }
  }
  this->UpdateProgress(0.9);
  bool remembered = false;
  if (status && !refined)
  {
    status = cache.CutTrees(request, motion, triangles, labels, result, remembered);
  }
  if (!status)
  {
    vtkErrorMacro(<< status.Message());
    return 0;
  }
  this->RememberedResultCount += remembered ? 1 : 0;
  WriteResult(output, this->SegmentArrayName, labels, request.Stages.NumberOfSegments, result,
    request.Refine);
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegMotionMerge::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "StartFromVertices: " << (this->StartFromVertices ? "On" : "Off") << "\n";
  os << indent << "NumberOfRefinementIterations: " << this->NumberOfRefinementIterations << "\n";
  os << indent << "VertexTreeMemoryLimit: " << this->VertexTreeMemoryLimit << " MiB\n";
  os << indent << "AlternativeGroupings: " << (this->AlternativeGroupings ? "On" : "Off") << "\n";
  os << indent << "Preview: " << (this->Preview ? "On" : "Off") << "\n";
  os << indent << "InputArrayName: " << (this->InputArrayName ? this->InputArrayName : "(none)")
     << "\n";
  os << indent
     << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "(none)")
     << "\n";
  os << indent << "TreeBuildCount: " << this->TreeBuildCount << "\n";
  os << indent << "RememberedResultCount: " << this->RememberedResultCount << "\n";
}
