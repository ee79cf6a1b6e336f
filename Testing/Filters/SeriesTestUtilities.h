/**
 * Helpers shared by the reader and writer tests (TestSequenceReader, TestSeriesWriter): a
 * temporary folder removed with its contents, an observer that collects message text, the cell
 * connectivity of a polydata, and a streaming producer of an in-memory series.
 */
#ifndef SeriesTestUtilities_h
#define SeriesTestUtilities_h

#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegPoseStreaming.h"

#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockDataSetAlgorithm.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace animseg_test
{
/// A fresh temporary folder named `prefix` + a random number, removed with its contents at the
/// end of the test.
class TempDir
{
public:
  explicit TempDir(const std::string& prefix)
  {
    std::random_device rd;
    for (;;)
    {
      this->Path =
        std::filesystem::temp_directory_path() / (prefix + std::to_string(rd()) + std::to_string(rd()));
      if (std::filesystem::create_directory(this->Path))
      {
        break;
      }
    }
  }
  ~TempDir()
  {
    std::error_code ec;
    std::filesystem::remove_all(this->Path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& name) const { return (this->Path / name).string(); }
  std::string str() const { return this->Path.string(); }
  std::filesystem::path Path;
};

/// Appends the text of every event it observes (error or warning messages) to `Text`.
struct MessageCollector : vtkCommand
{
  static MessageCollector* New() { return new MessageCollector; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Text += data ? static_cast<const char*>(data) : "";
  }
  std::string Text;
};

/// The cells of `pd` as one list: for each cell its number of points, then its point ids.
inline std::vector<vtkIdType> Connectivity(vtkPolyData* pd)
{
  std::vector<vtkIdType> ids;
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    pd->GetCellPoints(c, cell);
    ids.push_back(cell->GetNumberOfIds());
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
    {
      ids.push_back(cell->GetId(k));
    }
  }
  return ids;
}
/// A streaming producer (vtkAnimSegPoseStreaming) of the poses of `Series`: it advertises one
/// time step per pose (its time value, else its index) and each update outputs a series of the
/// requested pose alone (a shallow copy). FailAtPose >= 0 makes the update of that pose fail;
/// WholeSeriesPerUpdate makes every update bring the whole series instead (a faulty producer).
class PoseStreamer : public vtkMultiBlockDataSetAlgorithm
{
public:
  static PoseStreamer* New()
  {
    auto* result = new PoseStreamer;
    result->InitializeObjectBase();
    return result;
  }
  vtkTypeMacro(PoseStreamer, vtkMultiBlockDataSetAlgorithm);

  vtkSmartPointer<vtkDataObject> Series;
  int FailAtPose = -1;
  bool WholeSeriesPerUpdate = false;
  std::vector<int> PosesMade; ///< the pose of each execution, in order

protected:
  PoseStreamer() { this->SetNumberOfInputPorts(0); }

  std::vector<double> Times()
  {
    std::vector<double> times;
    for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(this->Series))
    {
      times.push_back(vtkAnimSegPoseSeries::GetPoseTime(pose, static_cast<double>(times.size())));
    }
    return times;
  }
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkAnimSegPoseStreaming::AdvertisePoses(out->GetInformationObject(0), this->Times());
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    const std::vector<double> times = this->Times();
    const int index = vtkAnimSegPoseStreaming::GetRequestedPose(out->GetInformationObject(0), times);
    this->PosesMade.push_back(index);
    if (index == this->FailAtPose)
    {
      vtkErrorMacro(<< "cannot make pose " << index << " (testing)");
      return 0;
    }
    vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(out, 0);
    const int count = this->WholeSeriesPerUpdate ? static_cast<int>(times.size()) : 1;
    for (int k = 0; k < count; ++k)
    {
      vtkNew<vtkPolyData> pose;
      pose->ShallowCopy(vtkAnimSegPoseSeries::GetPose(this->Series, count == 1 ? index : k));
      output->SetBlock(static_cast<unsigned int>(k), pose);
    }
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), times[static_cast<size_t>(index)]);
    return 1;
  }
};
} // namespace animseg_test

#endif
