/**
 * Helpers shared by the reader and writer tests (TestSequenceReader, TestSeriesWriter): a
 * temporary folder removed with its contents, an observer that collects message text, and the
 * cell connectivity of a polydata.
 */
#ifndef SeriesTestUtilities_h
#define SeriesTestUtilities_h

#include "vtkCommand.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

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
} // namespace animseg_test

#endif
