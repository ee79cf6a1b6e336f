#include "vtkAnimSegSeriesWriter.h"

#include "AnimSegIOUtilities.h"
#include "vtkAnimSegPoseSeries.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCommand.h"
#include "vtkDataObjectTree.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataWriter.h"

#include "animseg/Threads.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

vtkStandardNewMacro(vtkAnimSegSeriesWriter);

namespace
{
using AnimSegIOUtilities::ErrorCollector;
using AnimSegIOUtilities::Quote;

/// A name for a new sibling of `target` that does not exist yet.
fs::path UniqueSibling(const fs::path& target, const char* tag)
{
  static std::atomic<unsigned long> counter(0);
  const auto stamp = static_cast<unsigned long long>(
    std::chrono::steady_clock::now().time_since_epoch().count());
  for (int attempt = 0;; ++attempt)
  {
    std::ostringstream name;
    name << "." << target.filename().string() << "." << tag << "-" << ::getpid() << "-"
         << std::hex << stamp << "-" << counter++;
    fs::path candidate = target.parent_path() / name.str();
    std::error_code ec;
    if (!fs::exists(candidate, ec) || attempt > 100)
    {
      return candidate;
    }
  }
}

/// "" when `dir` may be replaced: empty, or only .pvd files, rest.vtp and a frames folder.
std::string CheckReplaceable(const fs::path& dir)
{
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; it != end; it.increment(ec))
  {
    if (ec)
    {
      break;
    }
    const std::string name = it->path().filename().string();
    std::error_code typeEc;
    const bool isFile = it->is_regular_file(typeEc);
    const bool isDir = it->is_directory(typeEc);
    const bool ok = (isFile && it->path().extension() == ".pvd") ||
      (isFile && name == "rest.vtp") || (isDir && name == "frames");
    if (!ok)
    {
      return Quote(dir.string()) + " exists and does not look like a series folder written by " +
        "vtkAnimSegSeriesWriter (it holds " + Quote(name) +
        "); not replacing it: choose another folder or remove it";
    }
  }
  if (ec)
  {
    return "cannot list the existing folder " + Quote(dir.string()) + ": " + ec.message();
  }
  return std::string();
}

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
} // namespace

//------------------------------------------------------------------------------
vtkAnimSegSeriesWriter::vtkAnimSegSeriesWriter()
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

//------------------------------------------------------------------------------
int vtkAnimSegSeriesWriter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  this->WrittenCollection.clear();
  vtkDataObject* series = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* rest = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkPolyData::GetData(inputVector[1], 0)
    : nullptr;
  this->InvokeEvent(vtkCommand::StartEvent, nullptr);
  const std::string error = this->WriteSeries(series, rest);
  this->InvokeEvent(vtkCommand::EndEvent, nullptr);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    if (this->GetErrorCode() == vtkErrorCode::NoError)
    {
      this->SetErrorCode(vtkErrorCode::UserError);
    }
    return 0;
  }
  this->WriteTime.Modified();
  return 1;
}

//------------------------------------------------------------------------------
std::string vtkAnimSegSeriesWriter::WriteSeries(vtkDataObject* series, vtkPolyData* rest)
{
  // --- Check the request.
  if (this->FileName.empty())
  {
    return "no FileName (target folder) given";
  }
  const std::string& name = this->SeriesName;
  if (name.empty() || name[0] == '.' || name.find_first_of("/\\<>&\"'") != std::string::npos)
  {
    return "SeriesName " + Quote(name) +
      " is not a plain file name (no '/', '\\', '<', '>', '&', quotes, no leading '.')";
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

  std::error_code ec;
  fs::path target = fs::absolute(fs::path(this->FileName), ec).lexically_normal();
  if (target.filename().empty())
  {
    target = target.parent_path(); // "out/" -> "out"
  }
  const fs::path parent = target.parent_path();
  if (target.filename().empty() || target.filename() == "." || target.filename() == ".." ||
    parent.empty())
  {
    return "cannot write a series to " + Quote(this->FileName) + ": not a usable folder name";
  }
  if (!fs::exists(parent, ec))
  {
    return "cannot write series " + Quote(this->FileName) + ": the parent folder " +
      Quote(parent.string()) + " does not exist";
  }
  if (!fs::is_directory(parent, ec))
  {
    return "cannot write series " + Quote(this->FileName) + ": " + Quote(parent.string()) +
      " is not a folder";
  }
  const bool replacing = fs::exists(target, ec);
  if (replacing)
  {
    if (!fs::is_directory(target, ec))
    {
      return Quote(target.string()) + " exists and is not a folder; not replacing it";
    }
    const std::string notReplaceable = CheckReplaceable(target);
    if (!notReplaceable.empty())
    {
      return notReplaceable;
    }
  }

  // Times: the poses' own when strictly increasing, else the indices.
  std::vector<double> times(poses.size());
  bool increasing = true;
  for (size_t i = 0; i < poses.size(); ++i)
  {
    times[i] = vtkAnimSegPoseSeries::GetPoseTime(poses[i], static_cast<double>(i));
    increasing = increasing && (i == 0 || times[i] > times[i - 1]);
  }
  if (!increasing)
  {
    vtkWarningMacro(<< "the pose times of the series written to " << Quote(this->FileName)
                    << " are not strictly increasing; writing the pose indices as timesteps");
    for (size_t i = 0; i < poses.size(); ++i)
    {
      times[i] = static_cast<double>(i);
    }
  }

  // --- Write everything into a temporary sibling folder.
  const fs::path temporary = UniqueSibling(target, "tmp");
  if (!fs::create_directory(temporary, ec) || ec)
  {
    return "cannot write series " + Quote(target.string()) + ": cannot create a folder in " +
      Quote(parent.string()) + (ec ? ": " + ec.message() : std::string());
  }
  auto fail = [&](const std::string& message) {
    std::error_code ignored;
    fs::remove_all(temporary, ignored);
    return message;
  };
  if (!fs::create_directory(temporary / "frames", ec) || ec)
  {
    return fail("cannot create " + Quote((temporary / "frames").string()) +
      (ec ? ": " + ec.message() : std::string()));
  }

  int written = 0;
  auto simulatedFailure = [&]() {
    return this->TestingFailAfterFiles >= 0 && written >= this->TestingFailAfterFiles;
  };
  int digits = 4;
  for (size_t n = poses.size() - 1; n >= 10000; n /= 10)
  {
    ++digits;
  }
  std::vector<std::string> relativeFiles(poses.size());
  for (size_t i = 0; i < poses.size(); ++i)
  {
    char index[32];
    std::snprintf(index, sizeof(index), "%0*zu", digits, i);
    relativeFiles[i] = "frames/" + name + "_" + index + ".vtp";
  }
  // Poses are written in parallel chunks of `threads`. Each worker writes a private deep copy
  // made on this thread, so that no VTK object (poses may share arrays and cell arrays) is
  // touched by two threads at once; the files do not depend on the thread count.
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
      // Always a copy, also with one thread: the XML writer's output depends on cached state
      // of shared arrays (e.g. the information keys a previous write left), a copy has none.
      copies[i - begin] = vtkSmartPointer<vtkPolyData>::New();
      copies[i - begin]->DeepCopy(poses[i]);
    }
    auto work = [&](size_t i) {
      errors[i - begin] = WritePolyData(
        copies[i - begin], temporary / relativeFiles[i], this->Compressor, this->CompressionLevel);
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
        return fail("cannot write " + vtkAnimSegPoseSeries::DescribePose(poses[i], int(i)) +
          " of series " + Quote(target.string()) + ": " + errors[i - begin]);
      }
      ++written;
    }
    if (last < end)
    {
      return fail("simulated failure (testing hook) before writing pose " + std::to_string(last));
    }
    this->UpdateProgress(0.95 * static_cast<double>(end) / static_cast<double>(poses.size()));
  }
  if (rest)
  {
    if (simulatedFailure())
    {
      return fail("simulated failure (testing hook) before writing the rest pose");
    }
    vtkNew<vtkPolyData> restCopy;
    restCopy->DeepCopy(rest);
    const std::string error =
      WritePolyData(restCopy, temporary / "rest.vtp", this->Compressor, this->CompressionLevel);
    if (!error.empty())
    {
      return fail("cannot write the rest pose of series " + Quote(target.string()) + ": " + error);
    }
    ++written;
  }
  if (simulatedFailure())
  {
    return fail("simulated failure (testing hook) before writing the .pvd file");
  }
  {
    const fs::path pvd = temporary / (name + ".pvd");
    std::ofstream out(pvd, std::ios::binary | std::ios::trunc);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (size_t i = 0; i < poses.size(); ++i)
    {
      out << "    <DataSet timestep=\"" << FormatTime(times[i]) << "\" group=\"\" part=\"0\" file=\""
          << relativeFiles[i] << "\"/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
    out.close();
    if (!out)
    {
      return fail("cannot write " + Quote(pvd.string()));
    }
    ++written;
  }

  // --- Swap the complete folder in.
  if (replacing)
  {
    const fs::path old = UniqueSibling(target, "old");
    fs::rename(target, old, ec);
    if (ec)
    {
      return fail("cannot replace " + Quote(target.string()) + ": renaming it aside failed: " +
        ec.message());
    }
    fs::rename(temporary, target, ec);
    if (ec)
    {
      std::error_code back;
      fs::rename(old, target, back);
      return fail("cannot move the new series into " + Quote(target.string()) + ": " +
        ec.message() + (back ? "; the earlier series is kept as " + Quote(old.string()) : ""));
    }
    std::error_code removeEc;
    fs::remove_all(old, removeEc);
    if (removeEc)
    {
      vtkWarningMacro(<< "wrote " << Quote(target.string()) << " but could not delete the earlier"
                      << " series moved to " << Quote(old.string()) << ": "
                      << removeEc.message());
    }
  }
  else
  {
    fs::rename(temporary, target, ec);
    if (ec)
    {
      return fail("cannot move the new series into " + Quote(target.string()) + ": " +
        ec.message());
    }
  }
  this->WrittenCollection = (target / (name + ".pvd")).string();
  this->UpdateProgress(1.0);
  return std::string();
}
