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

  vtkSmartPointer<vtkAnimSegSequenceReader> reader = OpenAnimation(commandLine);
  vtkMultiBlockDataSet* series = reader->GetSeriesOutput();
  vtkPolyData* restPose = reader->GetRestPoseOutput();
  const std::string fault = vtkAnimSegPoseSeries::Validate(series, restPose, 1, true);
  if (!fault.empty())
  {
    throw UsageError(commandLine.Positional("INPUT") + ": " + fault);
  }
  const std::string segmentationPath = commandLine.Positional("SEGMENTATION");
  animseg::Labels labels = EndsWith(segmentationPath, ".txt")
    ? ReadLabelFile(segmentationPath)
    : ReadLabelArray(segmentationPath, commandLine.Get("array"));

  const animseg::Points rest = vtkAnimSegEigen::ToPoints(restPose->GetPoints());
  animseg::PoseList frames;
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(series))
  {
    frames.push_back(vtkAnimSegEigen::ToPoints(pose->GetPoints()));
  }
  const animseg::Triangles triangles =
    vtkAnimSegEigen::ToTriangles(vtkAnimSegPoseSeries::GetPose(series, 0));
  if (labels.size() != rest.rows())
  {
    throw UsageError("the segmentation has " + std::to_string(labels.size()) +
      " labels but the animation has " + std::to_string(rest.rows()) + " vertices");
  }
  // Sparse ids (e.g. 0 and 20000000) renumbered, so that nothing is sized by an id's value.
  const int largestId = labels.size() > 0 ? labels.maxCoeff() : -1;
  if (largestId >= labels.size())
  {
    animseg::CompactLabels(labels);
  }

  auto check = [](const animseg::Status& status) {
    if (!status.IsOk())
    {
      throw UsageError("evaluate: " + status.Message());
    }
  };
  const auto start = std::chrono::steady_clock::now();
  animseg::SkinningErrorOptions options;
  animseg::SkinningErrorResult affine, rigid;
  check(animseg::ComputeSkinningError(rest, frames, labels, options, affine));
  const double seconds = SecondsSince(start);
  options.Fit = animseg::SkinningFit::Rigid;
  check(animseg::ComputeSkinningError(rest, frames, labels, options, rigid));
  const std::set<int> distinct(labels.data(), labels.data() + labels.size());
  const int disconnected = animseg::CountDisconnectedSegments(
    static_cast<int>(rest.rows()), triangles, labels);

  std::cout << std::fixed;
  std::cout << "vertices:              " << rest.rows() << "\n";
  std::cout << "frames:                " << frames.size() << " (rest pose: "
            << reader->GetRestPoseSource() << ")\n";
  std::cout << "segments:              " << distinct.size() << " (ids up to " << largestId
            << ")\n";
  std::cout << "connected:             "
            << (disconnected == 0 ? std::string("yes, every segment")
                                  : "no, " + std::to_string(disconnected) + " segment(s) in pieces")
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

  JsonObject json;
  json.Set("input", commandLine.Positional("INPUT"));
  json.Set("segmentation", segmentationPath);
  json.Set("vertices", static_cast<int>(rest.rows()));
  json.Set("frames", static_cast<int>(frames.size()));
  json.Set("segments", static_cast<int>(distinct.size()));
  json.Set("disconnected_segments", disconnected);
  json.Set("bounding_box_diagonal", affine.BoundingBoxDiagonal);
  json.Set("erms_affine", affine.ERMS);
  json.Set("erms_affine_scale_free", affine.ScaleFreeERMS);
  json.Set("erms_rigid", rigid.ERMS);
  json.Set("erms_rigid_scale_free", rigid.ScaleFreeERMS);
  json.Set("max_error_affine", affine.MaxError);
  json.Set("evaluation_seconds", seconds);
  std::vector<double> perFrame(affine.FrameERMS.data(), affine.FrameERMS.data() + affine.FrameERMS.size());
  json.Set("frame_erms_affine", perFrame);

  if (commandLine.Has("smooth"))
  {
    animseg::SmoothSkinningOptions smoothOptions;
    animseg::SkinningErrorResult smooth;
    animseg::SkinningWeights weights;
    const auto smoothStart = std::chrono::steady_clock::now();
    check(animseg::ComputeSmoothSkinningError(
      rest, frames, labels, triangles, smoothOptions, smooth, weights));
    std::cout << std::setprecision(3) << "E_RMS smooth (LBS):    " << smooth.ERMS << " raw, "
              << smooth.ScaleFreeERMS << " scale-free (" << smoothOptions.MaxInfluences
              << " influences, " << SecondsSince(smoothStart) << " s)\n";
    json.Set("erms_smooth", smooth.ERMS);
    json.Set("erms_smooth_scale_free", smooth.ScaleFreeERMS);
  }
  if (commandLine.Has("json"))
  {
    json.Write(commandLine.Get("json"));
  }
  return 0;
}
} // namespace animseg_cli
