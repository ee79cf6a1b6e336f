#include "vtkAnimSegSeriesWriter.h"

#include "AnimSegIOUtilities.h"
#include "AnimSegOutputSafety.h"
#include "AnimSegStagedFolder.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegPoseStreaming.h"
#include "vtkAnimSegPoseStreamingExecutive.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCommand.h"
#include "vtkDataObjectTree.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLPolyDataWriter.h"

#include "animseg/Threads.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>


namespace fs = std::filesystem;

vtkStandardNewMacro(vtkAnimSegSeriesWriter);

namespace
{
using AnimSegIOUtilities::ErrorCollector;
using AnimSegIOUtilities::Quote;

std::string WritePolyData(
  vtkPolyData* pd, const fs::path& file, int compressor, int compressionLevel)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  vtkNew<ErrorCollector> errors;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->SetInputData(pd);
  writer->SetFileName(file.string().c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  switch (compressor)
  {
    case vtkAnimSegSeriesWriter::NONE:
      writer->SetCompressorTypeToNone();
      break;
    case vtkAnimSegSeriesWriter::ZLIB:
      writer->SetCompressorTypeToZLib();
      break;
    default:
      writer->SetCompressorTypeToLZ4();
      break;
  }
  writer->SetCompressionLevel(compressionLevel);
  writer->SetHeaderTypeToUInt64();
  const int ok = writer->Write();
  if (!ok || errors->HasError || writer->GetErrorCode() != vtkErrorCode::NoError)
  {
    return "cannot write " + Quote(file.string()) +
      (errors->Message.empty() ? std::string() : ": " + errors->Message);
  }
  return std::string();
}

std::string FormatTime(double t)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.17g", t);
  return buffer;
}

/// A copy of `points` with coordinates of `type` (VTK_FLOAT, VTK_DOUBLE), rounded to nearest
/// where narrower. vtkPoints::DeepCopy converts into the receiver's type and drops cached ranges.
vtkSmartPointer<vtkPoints> CopyPoints(vtkPoints* points, int type)
{
  auto copy = vtkSmartPointer<vtkPoints>::New();
  copy->SetDataType(type);
  copy->DeepCopy(points);
  return copy;
}

/// The private copy of a pose that is written: always a copy, also with one thread, since the
/// XML writer's output depends on cached state of shared arrays (e.g. the information keys a
/// previous write left) and a copy has none. Without `withCells` only the points, point data
/// and field data are copied; `precision` is vtkAnimSegSeriesWriter::PointPrecision.
vtkSmartPointer<vtkPolyData> CopyForWriting(vtkPolyData* pose, bool withCells, int precision)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  vtkPoints* points = pose->GetPoints();
  const int type = !points ? VTK_VOID
    : precision == vtkAnimSegSeriesWriter::FLOAT ? VTK_FLOAT
    : precision == vtkAnimSegSeriesWriter::DOUBLE ? VTK_DOUBLE
                                                   : points->GetDataType();
  if (withCells)
  {
    copy->DeepCopy(pose);
    if (points && type != points->GetDataType())
    {
      copy->SetPoints(CopyPoints(points, type));
    }
    return copy;
  }
  if (points)
  {
    copy->SetPoints(CopyPoints(points, type));
  }
  copy->GetPointData()->DeepCopy(pose->GetPointData());
  copy->GetFieldData()->DeepCopy(pose->GetFieldData());
  return copy;
}

/// "" when FileName and SeriesName are usable, else the error.
std::string CheckNames(const std::string& fileName, const std::string& name)
{
  if (fileName.empty())
  {
    return "no FileName (target folder) given";
  }
  if (name.empty() || name[0] == '.' || name.find_first_of("/\\<>&\"'") != std::string::npos)
  {
    return "SeriesName " + Quote(name) +
      " is not a plain file name (no '/', '\\', '<', '>', '&', quotes, no leading '.')";
  }
  return std::string();
}

/// With WriteFrameCells off the rest pose carries the frames' triangles: "" when `rest` has those
/// of `series`, else the error (`context` names the poses checked).
std::string CheckRestCarriesCells(vtkDataObject* series, vtkPolyData* rest, const std::string& context)
{
  if (!rest)
  {
    return "WriteFrameCells is off, so a rest pose (input port 1) is needed: it carries the "
           "triangles of the frames";
  }
  const std::string fault = vtkAnimSegPoseSeries::Validate(series, rest, 1, false);
  if (!fault.empty())
  {
    return "WriteFrameCells is off, so the rest pose must have the triangles of the frames (" +
      context + "): " + fault;
  }
  return std::string();
}

/// The inputs of `poses` and `rest` (vtkAnimSegPoseSeries::GetPoseFileName): each pose's file
/// and its folder, the rest pose's file.
AnimSegOutput::InputPaths InputsOf(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest)
{
  AnimSegOutput::InputPaths inputs;
  for (vtkPolyData* pose : poses)
  {
    inputs.AddFileAndFolder(vtkAnimSegPoseSeries::GetPoseFileName(pose));
  }
  inputs.AddFile(rest ? vtkAnimSegPoseSeries::GetPoseFileName(rest) : std::string());
  return inputs;
}

/**
 * A series folder being written (class description, "Atomicity"): its file names, and the staged
 * folder (AnimSegStagedFolder) they go to until the swap into place. Unless committed, the staged
 * folder is removed when the object goes away.
 */
class StagedSeries
{
public:
  /// Checks the target folder `fileName` against `inputs` (nothing is created); "" or the error.
  std::string CheckTarget(const std::string& fileName, const AnimSegOutput::InputPaths& inputs)
  {
    return this->Folder.CheckTarget(fileName, inputs);
  }

  /// Creates the staged folder for `poses` poses of series `name` (and a rest pose when
  /// `withRest`), listing every file in its manifest first.
  std::string Create(const std::string& name, size_t poses, bool withRest)
  {
    this->Name = name;
    this->Digits = 4;
    for (size_t n = poses - 1; n >= 10000; n /= 10)
    {
      ++this->Digits;
    }
    std::string error = this->Folder.Create();
    if (!error.empty())
    {
      return error;
    }
    std::vector<std::string> files;
    for (size_t i = 0; i < poses; ++i)
    {
      files.push_back(this->FrameFile(i));
    }
    files.push_back(this->Name + ".pvd");
    if (withRest)
    {
      files.push_back("rest.vtp");
    }
    return this->Folder.Declare(files);
  }

  /// Name of frame `index` relative to DIR: "frames/NAME_0003.vtp".
  std::string FrameFile(size_t index) const
  {
    char number[32];
    std::snprintf(number, sizeof(number), "%0*zu", this->Digits, index);
    return "frames/" + this->Name + "_" + number + ".vtp";
  }

  /// Where `relative` (a name relative to DIR) is written now.
  fs::path Staged(const std::string& relative) const { return this->Folder.StagedPath(relative); }

  fs::path GetTarget() const { return this->Folder.GetTarget(); }
  fs::path CollectionFile() const { return this->GetTarget() / (this->Name + ".pvd"); }

  /// Writes the .pvd (one DataSet per frame, at `times`) and moves the folder into place; "" or
  /// the error. `warning` receives a message when the earlier DIR could not be removed.
  std::string Commit(const std::vector<double>& times, std::string& warning)
  {
    const fs::path pvd = this->Staged(this->Name + ".pvd");
    std::ofstream out(pvd, std::ios::binary | std::ios::trunc);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (size_t i = 0; i < times.size(); ++i)
    {
      out << "    <DataSet timestep=\"" << FormatTime(times[i]) << "\" group=\"\" part=\"0\" file=\""
          << this->FrameFile(i) << "\"/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
    out.close();
    if (!out)
    {
      return "cannot write " + Quote(pvd.string());
    }
    return this->Folder.Commit(warning);
  }

private:
  AnimSegStagedFolder Folder{ "series" };
  std::string Name;
  int Digits = 4;
};
} // namespace

/// The write in progress (for a stream, across updates) and the file count of the testing hook.
struct vtkAnimSegSeriesWriter::vtkInternals
{
  std::unique_ptr<StagedSeries> Staged;
  int FilesWritten = 0;
  std::vector<double> StreamTimes; ///< the input's time steps while streaming, else empty
  int NextPose = 0;                ///< the pose the current update of a stream brings
  std::vector<double> PoseTimes;   ///< the streamed poses' own times, in order

  /// Starts a write (an unfinished earlier one is abandoned).
  StagedSeries& Begin()
  {
    this->Staged.reset(new StagedSeries);
    this->FilesWritten = 0;
    this->PoseTimes.clear();
    return *this->Staged;
  }
  /// Ends the write; an uncommitted one's temporary folder is removed.
  void End()
  {
    this->Staged.reset();
    this->NextPose = 0;
    this->PoseTimes.clear();
  }
};

//------------------------------------------------------------------------------
vtkAnimSegSeriesWriter::vtkAnimSegSeriesWriter()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
}

vtkAnimSegSeriesWriter::~vtkAnimSegSeriesWriter() = default;

void vtkAnimSegSeriesWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "SeriesName: " << this->SeriesName << "\n";
  os << indent << "Compressor: "
     << (this->Compressor == NONE ? "None" : this->Compressor == ZLIB ? "ZLib" : "LZ4") << "\n";
  os << indent << "CompressionLevel: " << this->CompressionLevel << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "WriteFrameCells: " << (this->WriteFrameCells ? "On" : "Off") << "\n";
  os << indent << "PointPrecision: "
     << (this->PointPrecision == FLOAT ? "Float"
                                       : this->PointPrecision == DOUBLE ? "Double" : "Keep")
     << "\n";
  os << indent << "TestingFailAfterFiles: " << this->TestingFailAfterFiles << "\n";
}

void vtkAnimSegSeriesWriter::SetRestPoseData(vtkPolyData* rest)
{
  this->SetInputData(1, rest);
}

void vtkAnimSegSeriesWriter::SetRestPoseConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

int vtkAnimSegSeriesWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObjectTree");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

vtkExecutive* vtkAnimSegSeriesWriter::CreateDefaultExecutive()
{
  return vtkAnimSegPoseStreamingExecutive::New();
}

//------------------------------------------------------------------------------
int vtkAnimSegSeriesWriter::Write()
{
  this->Internals->End(); // a stream an earlier update left unfinished
  this->WrittenCollection.clear();
  this->SetErrorCode(vtkErrorCode::NoError);
  const int ok = this->Superclass::Write();
  if (ok && this->WrittenCollection.empty())
  {
    // The input failed to update (it reported why), so RequestData did not run or a stream
    // ended before its last pose.
    vtkInternals& stream = *this->Internals;
    const std::string what = stream.Staged
      ? "pose " + std::to_string(stream.NextPose) + " of " +
        std::to_string(stream.StreamTimes.size())
      : std::string("the series");
    stream.End();
    vtkErrorMacro(<< "nothing was written to " << Quote(this->FileName)
                  << ": the input failed to produce " << what);
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  return ok;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkAnimSegSeriesWriter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    return this->RequestUpdateExtent(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkAnimSegSeriesWriter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (!inInfo)
  {
    return 1;
  }
  vtkInternals& stream = *this->Internals;
  if (stream.NextPose == 0)
  {
    // A new write: stream when the input advertises its poses as time steps.
    stream.StreamTimes = vtkAnimSegPoseStreaming::GetPoseTimes(inInfo);
  }
  if (stream.StreamTimes.empty())
  {
    vtkAnimSegPoseStreaming::RequestWholeSeries(inInfo);
  }
  else
  {
    vtkAnimSegPoseStreaming::RequestPose(
      inInfo, stream.StreamTimes[static_cast<size_t>(stream.NextPose)]);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegSeriesWriter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector*)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  vtkDataObject* series = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* rest = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkPolyData::GetData(inputVector[1], 0)
    : nullptr;
  vtkInternals& stream = *this->Internals;
  const bool streaming = !stream.StreamTimes.empty();
  if (!streaming || stream.NextPose == 0)
  {
    this->WrittenCollection.clear();
    this->InvokeEvent(vtkCommand::StartEvent, nullptr);
  }
  bool last = true;
  const std::string error = streaming
    ? this->WriteStreamedPose(series, rest, stream.NextPose, last)
    : this->WriteSeries(series, rest);
  if (!error.empty())
  {
    stream.End();
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    this->InvokeEvent(vtkCommand::EndEvent, nullptr);
    vtkErrorMacro(<< error);
    if (this->GetErrorCode() == vtkErrorCode::NoError)
    {
      this->SetErrorCode(vtkErrorCode::UserError);
    }
    return 0;
  }
  if (!last)
  {
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  stream.End();
  this->InvokeEvent(vtkCommand::EndEvent, nullptr);
  this->WriteTime.Modified();
  return 1;
}

//------------------------------------------------------------------------------
std::string vtkAnimSegSeriesWriter::WriteSeries(vtkDataObject* series, vtkPolyData* rest)
{
  const std::string badNames = CheckNames(this->FileName, this->SeriesName);
  if (!badNames.empty())
  {
    return badNames;
  }
  if (!series)
  {
    return "no pose series on input port 0";
  }
  const std::vector<vtkPolyData*> poses = vtkAnimSegPoseSeries::CollectPoses(series);
  if (poses.empty())
  {
    return "nothing to write to " + Quote(this->FileName) + ": the series has no poses";
  }
  for (size_t i = 0; i < poses.size(); ++i)
  {
    if (!poses[i])
    {
      return "pose " + std::to_string(i) + " is not a vtkPolyData; cannot write it";
    }
  }
  StagedSeries& staged = this->Internals->Begin();
  std::string error = staged.CheckTarget(this->FileName, InputsOf(poses, rest));
  if (error.empty() && !this->WriteFrameCells)
  {
    error = CheckRestCarriesCells(series, rest, "every pose");
  }
  if (error.empty())
  {
    error = staged.Create(this->SeriesName, poses.size(), rest != nullptr);
  }
  if (!error.empty())
  {
    return error;
  }
  // Poses are written in parallel chunks of `threads`. Each worker writes a private copy made on
  // this thread, so that no VTK object (poses may share arrays and cell arrays) is touched by
  // two threads at once; the files do not depend on the thread count.
  const size_t threads = static_cast<size_t>(
    std::max(1, std::min(animseg::ResolveThreadCount(this->NumberOfThreads),
                  static_cast<int>(poses.size()))));
  for (size_t begin = 0; begin < poses.size(); begin += threads)
  {
    const size_t end = std::min(poses.size(), begin + threads);
    std::vector<vtkSmartPointer<vtkPolyData>> copies(end - begin);
    std::vector<std::string> errors(end - begin);
    for (size_t i = begin; i < end; ++i)
    {
      copies[i - begin] = CopyForWriting(poses[i], this->WriteFrameCells, this->PointPrecision);
    }
    auto work = [&](size_t i) {
      errors[i - begin] = WritePolyData(copies[i - begin], staged.Staged(staged.FrameFile(i)),
        this->Compressor, this->CompressionLevel);
    };
    std::vector<std::thread> pool;
    size_t last = end;
    for (size_t i = begin; i < end; ++i)
    {
      if (this->TestingFailAfterFiles >= 0 && i >= static_cast<size_t>(this->TestingFailAfterFiles))
      {
        last = i;
        break;
      }
      if (i + 1 < end)
      {
        pool.emplace_back(work, i);
      }
      else
      {
        work(i);
      }
    }
    for (std::thread& t : pool)
    {
      t.join();
    }
    for (size_t i = begin; i < last; ++i)
    {
      if (!errors[i - begin].empty())
      {
        return "cannot write " + vtkAnimSegPoseSeries::DescribePose(poses[i], int(i)) +
          " of series " + Quote(staged.GetTarget().string()) + ": " + errors[i - begin];
      }
      ++this->Internals->FilesWritten;
    }
    if (last < end)
    {
      return "simulated failure (testing hook) before writing pose " + std::to_string(last);
    }
    this->UpdateProgress(0.95 * static_cast<double>(end) / static_cast<double>(poses.size()));
  }
  std::vector<double> times(poses.size());
  for (size_t i = 0; i < poses.size(); ++i)
  {
    times[i] = vtkAnimSegPoseSeries::GetPoseTime(poses[i], static_cast<double>(i));
  }
  return this->FinishSeries(times, rest);
}

//------------------------------------------------------------------------------
std::string vtkAnimSegSeriesWriter::WriteStreamedPose(
  vtkDataObject* series, vtkPolyData* rest, int index, bool& last)
{
  vtkInternals& stream = *this->Internals;
  const size_t count = stream.StreamTimes.size();
  const std::string which = "streamed pose " + std::to_string(index) + " of " + std::to_string(count);
  const std::vector<vtkPolyData*> poses = vtkAnimSegPoseSeries::CollectPoses(series);
  if (poses.size() != 1 || !poses[0])
  {
    return which + ": the input should bring a series of one vtkPolyData pose per update, not " +
      (poses.size() == 1 ? std::string("a leaf of another type")
                         : std::to_string(poses.size()) + " leaves");
  }
  if (index == 0)
  {
    std::string error = CheckNames(this->FileName, this->SeriesName);
    StagedSeries& started = stream.Begin();
    if (error.empty())
    {
      error = started.CheckTarget(this->FileName, InputsOf(poses, rest));
    }
    if (error.empty() && !this->WriteFrameCells && !rest)
    {
      error = CheckRestCarriesCells(series, rest, which);
    }
    if (error.empty())
    {
      error = started.Create(this->SeriesName, count, rest != nullptr);
    }
    if (!error.empty())
    {
      return error;
    }
  }
  StagedSeries& staged = *stream.Staged;
  // Each pose's file is known only as it comes: none may lie in the target.
  const std::string touches = AnimSegOutput::CheckOutputAvoidsInputs(
    staged.GetTarget().string(), InputsOf(poses, nullptr));
  if (!touches.empty())
  {
    return "cannot write series " + Quote(this->FileName) + ": " + touches +
      "; choose another folder";
  }
  vtkPolyData* pose = poses[0];
  if (!this->WriteFrameCells)
  {
    const std::string error = CheckRestCarriesCells(series, rest, which);
    if (!error.empty())
    {
      return error;
    }
  }
  if (this->TestingFailAfterFiles >= 0 && stream.FilesWritten >= this->TestingFailAfterFiles)
  {
    return "simulated failure (testing hook) before writing pose " + std::to_string(index);
  }
  const std::string error = WritePolyData(CopyForWriting(pose, this->WriteFrameCells,
                                            this->PointPrecision),
    staged.Staged(staged.FrameFile(static_cast<size_t>(index))), this->Compressor,
    this->CompressionLevel);
  if (!error.empty())
  {
    return "cannot write " + vtkAnimSegPoseSeries::DescribePose(pose, index) + " of series " +
      Quote(staged.GetTarget().string()) + ": " + error;
  }
  ++stream.FilesWritten;
  stream.PoseTimes.push_back(vtkAnimSegPoseSeries::GetPoseTime(pose, static_cast<double>(index)));
  this->UpdateProgress(0.95 * static_cast<double>(index + 1) / static_cast<double>(count));
  last = static_cast<size_t>(index) + 1 == count;
  if (!last)
  {
    stream.NextPose = index + 1;
    return std::string();
  }
  return this->FinishSeries(stream.PoseTimes, rest);
}

//------------------------------------------------------------------------------
std::string vtkAnimSegSeriesWriter::FinishSeries(std::vector<double> times, vtkPolyData* rest)
{
  StagedSeries& staged = *this->Internals->Staged;
  int& written = this->Internals->FilesWritten;
  auto simulatedFailure = [&]() {
    return this->TestingFailAfterFiles >= 0 && written >= this->TestingFailAfterFiles;
  };
  // Times: the poses' own when strictly increasing, else the indices.
  bool increasing = true;
  for (size_t i = 1; i < times.size() && increasing; ++i)
  {
    increasing = times[i] > times[i - 1];
  }
  if (!increasing)
  {
    vtkWarningMacro(<< "the pose times of the series written to " << Quote(this->FileName)
                    << " are not strictly increasing; writing the pose indices as timesteps");
    for (size_t i = 0; i < times.size(); ++i)
    {
      times[i] = static_cast<double>(i);
    }
  }
  if (rest)
  {
    if (simulatedFailure())
    {
      return "simulated failure (testing hook) before writing the rest pose";
    }
    const std::string error =
      WritePolyData(CopyForWriting(rest, /*withCells*/ true, this->PointPrecision),
        staged.Staged("rest.vtp"), this->Compressor, this->CompressionLevel);
    if (!error.empty())
    {
      return "cannot write the rest pose of series " + Quote(staged.GetTarget().string()) + ": " +
        error;
    }
    ++written;
  }
  if (simulatedFailure())
  {
    return "simulated failure (testing hook) before writing the .pvd file";
  }
  std::string warning;
  const std::string error = staged.Commit(times, warning);
  if (!error.empty())
  {
    return error;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  this->WrittenCollection = staged.CollectionFile().string();
  this->UpdateProgress(1.0);
  return std::string();
}
