// animseg evaluate: the skinning error (E_RMS) of any segmentation of an animation.
#include "CliInput.h"
#include "CliOutputs.h"
#include "CliSupport.h"
#include "Commands.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkDataArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "animseg/GlobalSegmentation.h"
#include "animseg/MeshTopology.h"
#include "animseg/SkinningError.h"

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <sys/stat.h>

namespace animseg_cli
{
// Declared here too until Commands.h lists it.
int RunEvaluate(const Arguments& arguments);

namespace
{
bool EndsWith(const std::string& text, const std::string& suffix)
{
  if (text.size() < suffix.size())
  {
    return false;
  }
  std::string tail = text.substr(text.size() - suffix.size());
  for (char& c : tail)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return tail == suffix;
}

bool IsFolder(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

/// Integer labels from a text file: whitespace-separated integers, '#' starts a comment.
animseg::Labels ReadLabelFile(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw UsageError("cannot read the labels file '" + path + "'");
  }
  std::vector<int> values;
  std::string line;
  int lineNumber = 0;
  while (std::getline(in, line))
  {
    ++lineNumber;
    const size_t hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    std::istringstream words(line);
    for (std::string word; words >> word;)
    {
      char* end = nullptr;
      errno = 0;
      const long value = std::strtol(word.c_str(), &end, 10);
      if (*end != '\0' || errno == ERANGE || value < 0 || value > INT_MAX)
      {
        throw UsageError(path + ", line " + std::to_string(lineNumber) + ": '" + word +
          "' is not a segment id (a non-negative integer up to " + std::to_string(INT_MAX) + ")");
      }
      values.push_back(static_cast<int>(value));
    }
  }
  animseg::Labels labels(static_cast<Eigen::Index>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
  {
    labels[static_cast<Eigen::Index>(i)] = values[i];
  }
  return labels;
}

/// The labels of a mesh file (.vtp, .vtk, .ply, ...) or of the first pose of a series (a folder
/// or a .pvd, e.g. written by `animseg segment`).
animseg::Labels ReadLabelArray(const std::string& path, const std::string& arrayName)
{
  vtkSmartPointer<vtkPolyData> mesh;
  if (IsFolder(path) || EndsWith(path, ".pvd"))
  {
    vtkNew<vtkAnimSegSequenceReader> reader;
    reader->SetFileName(path.c_str());
    RunStage(reader, "reading the segmentation");
    mesh = vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), 0);
  }
  else
  {
    mesh = vtkSmartPointer<vtkPolyData>::New();
    const std::string error = vtkAnimSegSequenceReader::ReadMeshFile(path, mesh);
    if (!error.empty())
    {
      throw UsageError(error);
    }
  }
  vtkDataArray* array = mesh ? mesh->GetPointData()->GetArray(arrayName.c_str()) : nullptr;
  if (!array)
  {
    throw UsageError("'" + path + "' has no point array '" + arrayName +
      "' (choose one with --array NAME)");
  }
  if (array->GetNumberOfComponents() != 1)
  {
    throw UsageError("'" + path + "': array '" + arrayName + "' has " +
      std::to_string(array->GetNumberOfComponents()) + " components, expected 1");
  }
  animseg::Labels labels(array->GetNumberOfTuples());
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    const double x = array->GetComponent(i, 0);
    if (!(x >= 0.0) || x != std::floor(x) || x > INT_MAX)
    {
      std::ostringstream message;
      message << "'" << path << "': array '" << arrayName << "' has the value " << x
              << " at vertex " << i << " (segment ids are non-negative integers)";
      throw UsageError(message.str());
    }
    labels[i] = static_cast<int>(x);
  }
  return labels;
}
void DescribeEvaluateCommand(CommandLine& commandLine)
{
  AddInputArguments(commandLine);
  commandLine.AddPositional("SEGMENTATION",
    "the labels: a mesh file with a point array (.vtp, .vtk, .ply), a series (folder or .pvd, "
    "e.g. the output of `animseg segment`; its first pose), or a text file of one integer per "
    "vertex (.txt)");
  commandLine.AddOption("array", "NAME", "point array holding the segment ids", "SegmentId");
  commandLine.AddOption("smooth", "", "also fit smooth skinning weights and report their error");
  commandLine.AddOption("json", "FILE",
    "also write the figures as JSON (replacing only a report AnimSeg wrote; never an input)");
  AddCommonOptions(commandLine);
}

void Check(const animseg::Status& status)
{
  if (!status.IsOk())
  {
    throw UsageError("evaluate: " + status.Message());
  }
}

/// The animation and the segmentation to evaluate, read and checked against each other.
struct Evaluation
{
  vtkSmartPointer<vtkAnimSegSequenceReader> Reader;
  animseg::Points Rest;
  animseg::PoseList Frames;
  animseg::Triangles Triangles;
  animseg::Labels Labels;
  int LargestId = -1; // before compaction

  explicit Evaluation(const CommandLine& commandLine)
  {
    this->Reader = OpenAnimation(commandLine);
    vtkMultiBlockDataSet* series = this->Reader->GetSeriesOutput();
    vtkPolyData* restPose = this->Reader->GetRestPoseOutput();
    const std::string fault = vtkAnimSegPoseSeries::Validate(series, restPose, 1, true);
    if (!fault.empty())
    {
      throw UsageError(commandLine.Positional("INPUT") + ": " + fault);
    }
    const std::string segmentationPath = commandLine.Positional("SEGMENTATION");
    this->Labels = EndsWith(segmentationPath, ".txt")
      ? ReadLabelFile(segmentationPath)
      : ReadLabelArray(segmentationPath, commandLine.Get("array"));
    this->Rest = vtkAnimSegEigen::ToPoints(restPose->GetPoints());
    for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(series))
    {
      this->Frames.push_back(vtkAnimSegEigen::ToPoints(pose->GetPoints()));
    }
    this->Triangles = vtkAnimSegEigen::ToTriangles(vtkAnimSegPoseSeries::GetPose(series, 0));
    if (this->Labels.size() != this->Rest.rows())
    {
      throw UsageError("the segmentation has " + std::to_string(this->Labels.size()) +
        " labels but the animation has " + std::to_string(this->Rest.rows()) + " vertices");
    }
    // Sparse ids (e.g. 0 and 20000000) renumbered, so that nothing is sized by an id's value.
    this->LargestId = this->Labels.size() > 0 ? this->Labels.maxCoeff() : -1;
    if (this->LargestId >= this->Labels.size())
    {
      animseg::CompactLabels(this->Labels);
    }
  }
};

/// The rigid-assignment figures of a segmentation.
struct RigidAssignmentFigures
{
  animseg::SkinningErrorResult Affine, Rigid;
  double Seconds = 0.0; // of the affine evaluation
  size_t NumberOfSegments = 0;
  int Disconnected = 0;

  explicit RigidAssignmentFigures(const Evaluation& e)
  {
    const auto start = std::chrono::steady_clock::now();
    animseg::SkinningErrorOptions options;
    Check(animseg::ComputeSkinningError(e.Rest, e.Frames, e.Labels, options, this->Affine));
    this->Seconds = SecondsSince(start);
    options.Fit = animseg::SkinningFit::Rigid;
    Check(animseg::ComputeSkinningError(e.Rest, e.Frames, e.Labels, options, this->Rigid));
    const std::set<int> distinct(e.Labels.data(), e.Labels.data() + e.Labels.size());
    this->NumberOfSegments = distinct.size();
    this->Disconnected = animseg::CountDisconnectedSegments(
      static_cast<int>(e.Rest.rows()), e.Triangles, e.Labels);
  }

  void Print(const Evaluation& e) const
  {
    const animseg::SkinningErrorResult& affine = this->Affine;
    const animseg::SkinningErrorResult& rigid = this->Rigid;
    std::cout << std::fixed;
    std::cout << "vertices:              " << e.Rest.rows() << "\n";
    std::cout << "frames:                " << e.Frames.size() << " (rest pose: "
              << e.Reader->GetRestPoseSource() << ")\n";
    std::cout << "segments:              " << this->NumberOfSegments << " (ids up to "
              << e.LargestId << ")\n";
    std::cout << "connected:             "
              << (this->Disconnected == 0
                     ? std::string("yes, every segment")
                     : "no, " + std::to_string(this->Disconnected) + " segment(s) in pieces")
              << "\n";
    std::cout << "diagonal d:            " << std::setprecision(4) << affine.BoundingBoxDiagonal
              << " (rest pose bounding box)\n";
    std::cout << std::setprecision(3);
    std::cout << "E_RMS affine:          " << affine.ERMS << " raw, " << affine.ScaleFreeERMS
              << " scale-free (x 2/d)\n";
    std::cout << "E_RMS rigid (Kabsch):  " << rigid.ERMS << " raw, " << rigid.ScaleFreeERMS
              << " scale-free\n";
    std::cout << "max error (affine):    " << std::setprecision(5) << affine.MaxError
              << " mesh units (vertex " << affine.MaxErrorVertex << ", frame "
              << affine.MaxErrorFrame << ")\n";
  }

  void Report(const CommandLine& commandLine, const Evaluation& e, JsonObject& json) const
  {
    const animseg::SkinningErrorResult& affine = this->Affine;
    json.Set("input", commandLine.Positional("INPUT"));
    json.Set("segmentation", commandLine.Positional("SEGMENTATION"));
    json.Set("vertices", static_cast<int>(e.Rest.rows()));
    json.Set("frames", static_cast<int>(e.Frames.size()));
    json.Set("segments", static_cast<int>(this->NumberOfSegments));
    json.Set("disconnected_segments", this->Disconnected);
    json.Set("bounding_box_diagonal", affine.BoundingBoxDiagonal);
    json.Set("erms_affine", affine.ERMS);
    json.Set("erms_affine_scale_free", affine.ScaleFreeERMS);
    json.Set("erms_rigid", this->Rigid.ERMS);
    json.Set("erms_rigid_scale_free", this->Rigid.ScaleFreeERMS);
    json.Set("max_error_affine", affine.MaxError);
    json.Set("evaluation_seconds", this->Seconds);
    std::vector<double> perFrame(
      affine.FrameERMS.data(), affine.FrameERMS.data() + affine.FrameERMS.size());
    json.Set("frame_erms_affine", perFrame);
  }
};

/// --smooth: the error of a linear-blend skin with fitted weights, printed and reported.
void EvaluateSmoothSkinning(const Evaluation& e, JsonObject& json)
{
  animseg::SmoothSkinningOptions smoothOptions;
  animseg::SkinningErrorResult smooth;
  animseg::SkinningWeights weights;
  const auto smoothStart = std::chrono::steady_clock::now();
  Check(animseg::ComputeSmoothSkinningError(
    e.Rest, e.Frames, e.Labels, e.Triangles, smoothOptions, smooth, weights));
  std::cout << std::setprecision(3) << "E_RMS smooth (LBS):    " << smooth.ERMS << " raw, "
            << smooth.ScaleFreeERMS << " scale-free (" << smoothOptions.MaxInfluences
            << " influences, " << SecondsSince(smoothStart) << " s)\n";
  json.Set("erms_smooth", smooth.ERMS);
  json.Set("erms_smooth_scale_free", smooth.ScaleFreeERMS);
}
} // namespace

int RunEvaluate(const Arguments& arguments)
{
  CommandLine commandLine("evaluate",
    "Prints the skinning error of a segmentation of INPUT (Kavan et al. 2010): rigid assignment "
    "with a least-squares affine transform per segment and frame, E_RMS = 1000 ||A - A'||_F / "
    "sqrt(3 n k) over all n vertices and k frames (the rest pose is not a frame), its scale-free "
    "variant (x 2 / d, d the rest pose's bounding-box diagonal), the rigid (Kabsch) variant, and "
    "with --smooth the error of a linear-blend skin with fitted weights (at most 4 bones per "
    "vertex, its segment's and its neighbours').");
  DescribeEvaluateCommand(commandLine);
  if (!commandLine.Parse(arguments))
  {
    return 0;
  }
  ApplyCommonOptions(commandLine);
  if (commandLine.Has("json"))
  {
    AnimSegOutput::InputPaths inputs = AnimationInputs(commandLine);
    AddAnimationInputs(commandLine.Positional("SEGMENTATION"), inputs);
    OutputPlan(inputs).File("--json", "report", commandLine.Get("json"));
  }

  const Evaluation evaluation(commandLine);
  const RigidAssignmentFigures figures(evaluation);
  figures.Print(evaluation);
  JsonObject json;
  figures.Report(commandLine, evaluation, json);
  if (commandLine.Has("smooth"))
  {
    EvaluateSmoothSkinning(evaluation, json);
  }
  if (commandLine.Has("json"))
  {
    json.Write(commandLine.Get("json"));
  }
  return 0;
}
} // namespace animseg_cli
