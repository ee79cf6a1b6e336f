#include "vtkAnimSegMotionMerge.h"

#include "AnimSegLabelArrays.h"
#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/MotionMerge.h"
#include "animseg/Threads.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <tuple>
#include <utility>

vtkStandardNewMacro(vtkAnimSegMotionMerge);

struct vtkAnimSegMotionMerge::vtkInternals
{
  bool Valid = false;
  vtkMTimeType InputTime = 0;
  bool FromVertices = false;
  int NumberOfPoses = 0;
  const vtkPolyData* Rest = nullptr;
  animseg::Labels Initial;
  int MergeCost = 0;
  bool WithVertexTrees = false;
  /// The trees, initial-major (animseg::BuildTreesAndCutAndRefine): per initial segmentation
  /// (the input's, then single vertices WithVertexTrees), the affine-cost tree then the
  /// rigid-cost one, as MergeCost selects. Trees.front() is the one a plain cut uses.
  std::vector<animseg::MotionMergeTree> Trees;

  /// A refined result of the cached trees (RefineResult), remembered so that returning to a
  /// count already visited (a viewer's slider going back and forth) costs a copy, not a
  /// refinement. Cleared with the trees; the parameters that change the result are the key.
  struct RefinedKey
  {
    int NumberOfSegments;
    int Iterations;
    double TwoStageFactor;
    double MultiLevelFactor;
    bool MultiLevelRigidTreesOnly;
    bool RegroupLastMerge;
    double SpectralGroupingFactor;
    bool operator<(const RefinedKey& other) const
    {
      return std::tie(this->NumberOfSegments, this->Iterations, this->TwoStageFactor,
               this->MultiLevelFactor, this->MultiLevelRigidTreesOnly, this->RegroupLastMerge,
               this->SpectralGroupingFactor) <
        std::tie(other.NumberOfSegments, other.Iterations, other.TwoStageFactor,
          other.MultiLevelFactor, other.MultiLevelRigidTreesOnly, other.RegroupLastMerge,
          other.SpectralGroupingFactor);
    }
  };
  struct RefinedResult
  {
    animseg::Labels Labels;
    animseg::MotionMergeRefineResult Result; ///< its error and the variant it came from
  };
  std::map<RefinedKey, RefinedResult> Refined;
  /// Bound on the remembered results (each holds #V labels).
  static constexpr size_t MaximumRefinedResults = 64;
};


vtkAnimSegMotionMerge::vtkAnimSegMotionMerge()
  : Internals(new vtkInternals)
{
  this->UseRestPosePort();
  this->SetInputArrayName("SegmentId");
  this->SetSegmentArrayName("SegmentId");
}

vtkAnimSegMotionMerge::~vtkAnimSegMotionMerge()
{
  this->SetInputArrayName(nullptr);
  this->SetSegmentArrayName(nullptr);
}

int vtkAnimSegMotionMerge::GetNumberOfInitialSegments() const
{
  return this->Internals->Valid ? this->Internals->Trees.front().MaximumNumberOfSegments() : 0;
}

int vtkAnimSegMotionMerge::GetMinimumNumberOfSegments() const
{
  return this->Internals->Valid ? this->Internals->Trees.front().MinimumNumberOfSegments() : 0;
}

int vtkAnimSegMotionMerge::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkMultiBlockDataSet* output)
{
  if (!this->SegmentArrayName || !*this->SegmentArrayName)
  {
    vtkErrorMacro(<< "SegmentArrayName is empty");
    return 0;
  }
  const vtkIdType n = poses[0]->GetNumberOfPoints();
  animseg::Labels initial;
  if (this->StartFromVertices)
  {
    initial = animseg::SingleVertexLabels(static_cast<int>(n));
  }
  else
  {
    vtkDataArray* array = this->InputArrayName
      ? poses[0]->GetPointData()->GetArray(this->InputArrayName)
      : nullptr;
    if (!array)
    {
      vtkErrorMacro(<< "the first pose has no point array '"
                    << (this->InputArrayName ? this->InputArrayName : "")
                    << "' with the initial segmentation (run the over-segmentation first, or "
                       "turn StartFromVertices on)");
      return 0;
    }
    if (array->GetNumberOfTuples() != n)
    {
      vtkErrorMacro(<< "the initial segmentation '" << this->InputArrayName << "' has "
                    << array->GetNumberOfTuples() << " values but the poses have " << n
                    << " points");
      return 0;
    }
    std::string error;
    if (!AnimSegLabelArrays::ToLabels(array, poses[0], 0, this->InputArrayName, initial, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }

  vtkInternals& cache = *this->Internals;
  const vtkMTimeType inputTime = vtkAnimSegPoseSeries::GetModificationTime(poses, rest);
  // The trajectories, stored once per execution (in the points' own precision) when needed.
  animseg::Trajectories trajectories;
  bool stored = false;
  auto storeTrajectories = [&]() {
    if (stored)
    {
      return animseg::Status::Ok();
    }
    const animseg::Status status = vtkAnimSegEigen::ToTrajectories(
      rest, poses, trajectories, this->GetResolvedNumberOfThreads());
    stored = static_cast<bool>(status);
    return status;
  };
  animseg::MotionMergeRefineParameters parameters;
  parameters.RefinementIterations = this->MaximumNumberOfRefinementIterations;
  parameters.TwoStageFactor = this->TwoStageFactor;
  parameters.MultiLevelFactor = this->MultiLevelFactor;
  parameters.MultiLevelRigidTreesOnly = this->MultiLevelRigidTreesOnly;
  parameters.RegroupLastMerge = this->RegroupLastMerge;
  parameters.SpectralGroupingFactor = this->SpectralGroupingFactor;
  animseg::Labels labels;
  animseg::MotionMergeRefineResult result;
  bool refined = false; // by the tree build itself (BuildTreesAndCutAndRefine)
  const bool withVertexTrees = !this->StartFromVertices &&
    animseg::VertexTreesFit(
      static_cast<int>(n), static_cast<int>(poses.size()), this->VertexTreeMemoryLimit);
  const bool reuse = cache.Valid && cache.InputTime == inputTime &&
    cache.FromVertices == this->StartFromVertices &&
    cache.NumberOfPoses == static_cast<int>(poses.size()) && cache.Rest == rest &&
    cache.Initial.size() == initial.size() && cache.Initial == initial &&
    cache.MergeCost == this->MergeCost && cache.WithVertexTrees == withVertexTrees;
  if (!reuse)
  {
    cache.Valid = false;
    cache.Refined.clear();
    const int count = static_cast<int>(poses.size());
    const int threads = this->GetResolvedNumberOfThreads();
    const animseg::Triangles triangles = vtkAnimSegEigen::ToTriangles(poses[0]);
    std::vector<animseg::MotionMergeCost> costs;
    if (this->MergeCost != RIGID)
    {
      costs.push_back(animseg::MotionMergeCost::Affine);
    }
    if (this->MergeCost != AFFINE)
    {
      costs.push_back(animseg::MotionMergeCost::Rigid);
    }
    std::vector<animseg::Labels> initials{ initial };
    if (withVertexTrees)
    {
      initials.push_back(animseg::SingleVertexLabels(static_cast<int>(n)));
    }
    animseg::Status status = storeTrajectories();
    this->UpdateProgress(0.2);
    cache.Trees.clear();
    if (status && this->RefineResult)
    {
      // Trees and refinement overlapped: a tree's refinements start as soon as it is built.
      status = animseg::BuildTreesAndCutAndRefine(trajectories, triangles, initials, costs,
        this->NumberOfSegments, parameters, cache.Trees, labels, result, threads);
      refined = static_cast<bool>(status);
    }
    else
    {
      for (size_t i = 0; i < initials.size() && status; ++i)
      {
        std::vector<animseg::MotionMergeTree> trees;
        status = animseg::BuildMotionMergeTrees(
          trajectories, triangles, initials[i], costs, trees, threads);
        std::move(trees.begin(), trees.end(), std::back_inserter(cache.Trees));
      }
    }
    if (!status)
    {
      vtkErrorMacro(<< status.Message());
      return 0;
    }
    cache.Valid = true;
    cache.InputTime = inputTime;
    cache.FromVertices = this->StartFromVertices;
    cache.NumberOfPoses = count;
    cache.Rest = rest;
    cache.Initial = initial;
    cache.MergeCost = this->MergeCost;
    cache.WithVertexTrees = withVertexTrees;
    ++this->TreeBuildCount;
  }
  this->UpdateProgress(0.9);

  double residual = 0.0;
  const vtkInternals::RefinedKey key{ this->NumberOfSegments,
    this->MaximumNumberOfRefinementIterations, this->TwoStageFactor, this->MultiLevelFactor,
    this->MultiLevelRigidTreesOnly, this->RegroupLastMerge, this->SpectralGroupingFactor };
  const auto remembered = this->RefineResult ? cache.Refined.find(key) : cache.Refined.end();
  if (remembered != cache.Refined.end())
  {
    labels = remembered->second.Labels;
    result = remembered->second.Result;
    residual = result.Error;
    ++this->RememberedResultCount;
  }
  else if (this->RefineResult)
  {
    animseg::Status status = refined ? animseg::Status::Ok() : storeTrajectories();
    if (status && !refined)
    {
      std::vector<const animseg::MotionMergeTree*> trees;
      for (const animseg::MotionMergeTree& tree : cache.Trees)
      {
        trees.push_back(&tree);
      }
      status = animseg::CutAndRefine(trees, trajectories, vtkAnimSegEigen::ToTriangles(poses[0]),
        this->NumberOfSegments, parameters, labels, result, this->GetResolvedNumberOfThreads());
    }
    if (!status)
    {
      vtkErrorMacro(<< status.Message());
      return 0;
    }
    residual = result.Error;
    if (cache.Refined.size() >= vtkInternals::MaximumRefinedResults)
    {
      cache.Refined.clear();
    }
    cache.Refined[key] = { labels, result };
  }
  else
  {
    const animseg::MotionMergeTree& tree = cache.Trees.front();
    const animseg::Status status = tree.Cut(this->NumberOfSegments, labels);
    if (!status)
    {
      vtkErrorMacro(<< status.Message());
      return 0;
    }
    residual = tree.TotalResidual(this->NumberOfSegments);
  }
  vtkSmartPointer<vtkIntArray> segments =
    vtkAnimSegEigen::ToIntArray(labels, this->SegmentArrayName);
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(output))
  {
    pose->GetPointData()->AddArray(segments);
  }
  vtkNew<vtkIntArray> count;
  count->SetName("NumberOfSegments");
  count->InsertNextValue(this->NumberOfSegments);
  output->GetFieldData()->AddArray(count);
  vtkNew<vtkDoubleArray> residualArray;
  residualArray->SetName("MotionMergeResidual");
  residualArray->InsertNextValue(residual);
  output->GetFieldData()->AddArray(residualArray);
  if (this->RefineResult)
  {
    // Which variant the refined result came from.
    const std::pair<const char*, bool> flags[] = {
      { "MotionMergeUsedTwoStage", result.UsedTwoStage },
      { "MotionMergeUsedRegrouping", result.UsedRegrouping },
      { "MotionMergeUsedSpectralGrouping", result.UsedSpectralGrouping },
    };
    for (const auto& [name, used] : flags)
    {
      vtkNew<vtkIntArray> flag;
      flag->SetName(name);
      flag->InsertNextValue(used ? 1 : 0);
      output->GetFieldData()->AddArray(flag);
    }
  }
  return 1;
}

void vtkAnimSegMotionMerge::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "StartFromVertices: " << (this->StartFromVertices ? "On" : "Off") << "\n";
  os << indent << "InputArrayName: " << (this->InputArrayName ? this->InputArrayName : "(none)")
     << "\n";
  os << indent
     << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "(none)")
     << "\n";
  os << indent << "RefineResult: " << (this->RefineResult ? "On" : "Off") << "\n";
  os << indent << "MaximumNumberOfRefinementIterations: "
     << this->MaximumNumberOfRefinementIterations << "\n";
  os << indent << "TwoStageFactor: " << this->TwoStageFactor << "\n";
  os << indent << "MultiLevelFactor: " << this->MultiLevelFactor << "\n";
  os << indent << "MultiLevelRigidTreesOnly: " << this->MultiLevelRigidTreesOnly << "\n";
  os << indent << "RegroupLastMerge: " << this->RegroupLastMerge << "\n";
  os << indent << "SpectralGroupingFactor: " << this->SpectralGroupingFactor << "\n";
  os << indent << "VertexTreeMemoryLimit: " << this->VertexTreeMemoryLimit << " MiB\n";
  os << indent << "MergeCost: "
     << (this->MergeCost == RIGID ? "Rigid"
           : this->MergeCost == AFFINE_AND_RIGID ? "AffineAndRigid"
                                                 : "Affine")
     << "\n";
  os << indent << "TreeBuildCount: " << this->TreeBuildCount << "\n";
  os << indent << "RememberedResultCount: " << this->RememberedResultCount << "\n";
}
