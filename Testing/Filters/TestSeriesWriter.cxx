// Tests of vtkAnimSegSeriesWriter: the folder layout, read -> write -> read round trips
// (points, connectivity, every array, time values, rest pose), atomic replacement, errors, and
// the safety of outputs (the manifest, foreign and legacy folders, inputs, killed and interrupted
// writes).
#include "AnimSegOutputManifest.h"
#include "AnimSegTemporaryRegistry.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkAnimSegSeriesWriter.h"
#include "vtkAnimSegSyntheticAnimationSource.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include "SeriesTestUtilities.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace
{
using animseg_test::Connectivity;

struct TempDir : animseg_test::TempDir
{
  TempDir()
    : animseg_test::TempDir("animseg-writer-test-")
  {
  }
};

/// Runs an algorithm, collecting its error (and optionally warning) messages.
bool RunAlgorithm(vtkAlgorithm* algorithm, std::string* errors = nullptr, std::string* warnings = nullptr)
{
  using Collector = animseg_test::MessageCollector;
  vtkNew<Collector> collector, warningCollector;
  algorithm->AddObserver(vtkCommand::ErrorEvent, collector);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, collector);
  algorithm->AddObserver(vtkCommand::WarningEvent, warningCollector);
  algorithm->Modified();
  int ok = 0;
  if (auto* writer = vtkAnimSegSeriesWriter::SafeDownCast(algorithm))
  {
    ok = writer->Write();
  }
  else
  {
    ok = algorithm->GetExecutive()->Update();
  }
  algorithm->RemoveAllObservers();
  algorithm->GetExecutive()->RemoveAllObservers();
  if (errors)
  {
    *errors = collector->Text;
  }
  if (warnings)
  {
    *warnings = warningCollector->Text;
  }
  return ok && collector->Text.empty();
}

/// A small animated strip: a 4 x 3 grid of points, 12 triangles, moving with pose k, with point,
/// cell and field arrays of several types; one shared per-vertex array over all poses.
vtkSmartPointer<vtkMultiBlockDataSet> MakeSeries(int poses, bool withTimes = true)
{
  auto series = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  series->SetNumberOfBlocks(poses);
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j < 2; ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType a = j * 4 + i, b = a + 1, c = a + 4, d = a + 5;
      const vtkIdType t1[3] = { a, b, d }, t2[3] = { a, d, c };
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
  vtkNew<vtkIntArray> shared;
  shared->SetName("SegmentId");
  for (int v = 0; v < 12; ++v)
  {
    shared->InsertNextValue(v % 3);
  }
  for (int k = 0; k < poses; ++k)
  {
    vtkNew<vtkPolyData> pd;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (int v = 0; v < 12; ++v)
    {
      points->InsertNextPoint(
        (v % 4) + 0.1 * k + 1.0 / 3.0, (v / 4) * (1.0 + 0.01 * k), std::sin(0.3 * v + k));
    }
    pd->SetPoints(points);
    pd->SetPolys(polys);
    pd->GetPointData()->AddArray(shared);
    vtkNew<vtkFloatArray> vec;
    vec->SetName("Displacement");
    vec->SetNumberOfComponents(3);
    for (int v = 0; v < 12; ++v)
    {
      vec->InsertNextTuple3(0.5 * k, -v, 1.0f / (v + 1));
    }
    pd->GetPointData()->AddArray(vec);
    vtkNew<vtkUnsignedCharArray> color;
    color->SetName("SegmentColor");
    color->SetNumberOfComponents(3);
    for (int c = 0; c < 12; ++c)
    {
      color->InsertNextTuple3(c * 20, 255 - c, k);
    }
    pd->GetCellData()->AddArray(color);
    vtkNew<vtkStringArray> label;
    label->SetName("Label");
    label->InsertNextValue("pose " + std::to_string(k));
    pd->GetFieldData()->AddArray(label);
    if (withTimes)
    {
      vtkAnimSegPoseSeries::SetPoseTime(pd, 0.1 + 0.5 * k);
    }
    series->SetBlock(k, pd);
  }
  return series;
}

vtkSmartPointer<vtkPolyData> MakeRest()
{
  auto series = MakeSeries(1, false);
  auto rest = vtkSmartPointer<vtkPolyData>::New();
  rest->DeepCopy(vtkAnimSegPoseSeries::GetPose(series, 0));
  for (vtkIdType v = 0; v < rest->GetNumberOfPoints(); ++v)
  {
    double p[3];
    rest->GetPoint(v, p);
    p[2] = 0.0;
    rest->GetPoints()->SetPoint(v, p);
  }
  return rest;
}

void ExpectSameArrays(vtkFieldData* a, vtkFieldData* b, const std::set<std::string>& skip)
{
  int compared = 0;
  for (int i = 0; i < a->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* x = a->GetAbstractArray(i);
    const std::string name = x->GetName() ? x->GetName() : "";
    if (skip.count(name))
    {
      continue;
    }
    vtkAbstractArray* y = b->GetAbstractArray(name.c_str());
    ASSERT_NE(y, nullptr) << "array " << name << " missing after the round trip";
    EXPECT_EQ(x->GetDataType(), y->GetDataType()) << name;
    ASSERT_EQ(x->GetNumberOfComponents(), y->GetNumberOfComponents()) << name;
    ASSERT_EQ(x->GetNumberOfTuples(), y->GetNumberOfTuples()) << name;
    for (vtkIdType t = 0; t < x->GetNumberOfValues(); ++t)
    {
      ASSERT_EQ(x->GetVariantValue(t), y->GetVariantValue(t)) << name << " value " << t;
    }
    ++compared;
  }
  int others = 0;
  for (int i = 0; i < b->GetNumberOfArrays(); ++i)
  {
    others += skip.count(b->GetAbstractArray(i)->GetName()) ? 0 : 1;
  }
  EXPECT_EQ(compared, others) << "the round trip added arrays";
}

/// Same points (exactly), connectivity and arrays; the bookkeeping field arrays are skipped.
void ExpectSamePose(vtkPolyData* a, vtkPolyData* b)
{
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  EXPECT_EQ(a->GetPoints()->GetDataType(), b->GetPoints()->GetDataType());
  for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v)
  {
    double p[3], q[3];
    a->GetPoint(v, p);
    b->GetPoint(v, q);
    ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << "vertex " << v;
  }
  EXPECT_EQ(Connectivity(a), Connectivity(b));
  ExpectSameArrays(a->GetPointData(), b->GetPointData(), {});
  ExpectSameArrays(a->GetCellData(), b->GetCellData(), {});
  ExpectSameArrays(a->GetFieldData(), b->GetFieldData(),
    { vtkAnimSegPoseSeries::FileNameArrayName(), vtkAnimSegPoseSeries::TimeArrayName() });
}

std::vector<std::string> Entries(const fs::path& dir)
{
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
  {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Every file under `dir`: its path relative to `dir` and its bytes.
std::map<std::string, std::string> FolderFiles(const fs::path& dir)
{
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
  {
    if (entry.is_regular_file())
    {
      files[fs::relative(entry.path(), dir).string()] = Slurp(entry.path().string());
    }
  }
  return files;
}

/// A .vtp file read with VTK's own reader.
vtkSmartPointer<vtkPolyData> ReadVTP(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

vtkSmartPointer<vtkAnimSegSequenceReader> ReadBack(const std::string& path)
{
  auto reader = vtkSmartPointer<vtkAnimSegSequenceReader>::New();
  reader->SetFileName(path.c_str());
  std::string errors;
  EXPECT_TRUE(RunAlgorithm(reader, &errors)) << errors;
  return reader;
}
} // namespace

//------------------------------------------------------------------------------
TEST(SeriesWriter, LayoutAndRoundTrip)
{
  TempDir dir;
  auto series = MakeSeries(3);
  auto rest = MakeRest();
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputData(series);
  writer->SetRestPoseData(rest);
  writer->SetFileName((dir / "out").c_str());
  std::string errors;
  ASSERT_TRUE(RunAlgorithm(writer, &errors)) << errors;
  EXPECT_EQ(std::string(writer->GetWrittenCollectionFileName()), dir / "out/series.pvd");

  // DIR/series.pvd, DIR/frames/series_NNNN.vtp, DIR/rest.vtp and the manifest; nothing left
  // beside DIR.
  EXPECT_EQ(Entries(dir.Path), (std::vector<std::string>{ "out" }));
  EXPECT_EQ(Entries(dir.Path / "out"),
    (std::vector<std::string>{ ".animseg-manifest", "frames", "rest.vtp", "series.pvd" }));
  EXPECT_EQ(Entries(dir.Path / "out/frames"),
    (std::vector<std::string>{ "series_0000.vtp", "series_0001.vtp", "series_0002.vtp" }));
  {
    std::ifstream in(dir / "out/frames/series_0001.vtp", std::ios::binary);
    std::string head(400, '\0');
    in.read(&head[0], 400);
    EXPECT_TRUE(Contains(head, "compressor=\"vtkLZ4DataCompressor\"")) << head;
    EXPECT_TRUE(Contains(head, "format=\"appended\"")) << head;
  }

  // Read back (the folder, then the .pvd): identical poses, times and rest pose.
  for (const std::string path : { dir / "out", dir / "out/series.pvd" })
  {
    SCOPED_TRACE(path);
    auto reader = ReadBack(path);
    vtkMultiBlockDataSet* back = reader->GetSeriesOutput();
    ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(back), 3);
    for (int k = 0; k < 3; ++k)
    {
      vtkPolyData* a = vtkAnimSegPoseSeries::GetPose(series, k);
      vtkPolyData* b = vtkAnimSegPoseSeries::GetPose(back, k);
      ExpectSamePose(a, b);
      EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(b, -1), vtkAnimSegPoseSeries::GetPoseTime(a, -2));
    }
    EXPECT_EQ(std::string(reader->GetRestPoseSource()), dir / "out/rest.vtp");
    ExpectSamePose(rest, reader->GetRestPoseOutput());

    // Write what was read, read again: still identical (a second round trip).
    vtkNew<vtkAnimSegSeriesWriter> again;
    again->SetInputData(back);
    again->SetRestPoseData(reader->GetRestPoseOutput());
    again->SetFileName((dir / "again").c_str());
    again->SetSeriesName("copy");
    ASSERT_TRUE(RunAlgorithm(again, &errors)) << errors;
    auto reader2 = ReadBack(dir / "again");
    for (int k = 0; k < 3; ++k)
    {
      ExpectSamePose(vtkAnimSegPoseSeries::GetPose(back, k),
        vtkAnimSegPoseSeries::GetPose(reader2->GetSeriesOutput(), k));
      EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(
                  vtkAnimSegPoseSeries::GetPose(reader2->GetSeriesOutput(), k), -1),
        0.1 + 0.5 * k);
    }
    ExpectSamePose(rest, reader2->GetRestPoseOutput());
  }
}

TEST(SeriesWriter, EveryCompressorRoundTrips)
{
  TempDir dir;
  auto series = MakeSeries(2);
  const std::pair<int, const char*> compressors[] = { { vtkAnimSegSeriesWriter::NONE, nullptr },
    { vtkAnimSegSeriesWriter::LZ4, "vtkLZ4DataCompressor" },
    { vtkAnimSegSeriesWriter::ZLIB, "vtkZLibDataCompressor" } };
  for (const auto& [compressor, name] : compressors)
  {
    SCOPED_TRACE(compressor);
    const std::string folder = dir / ("c" + std::to_string(compressor));
    vtkNew<vtkAnimSegSeriesWriter> writer;
    writer->SetInputData(series);
    writer->SetCompressor(compressor);
    writer->SetFileName(folder.c_str());
    std::string errors;
    ASSERT_TRUE(RunAlgorithm(writer, &errors)) << errors;
    std::ifstream in(folder + "/frames/series_0001.vtp", std::ios::binary);
    std::string head(400, '\0');
    in.read(&head[0], 400);
    EXPECT_EQ(Contains(head, "compressor="), name != nullptr) << head;
    if (name)
    {
      EXPECT_TRUE(Contains(head, name)) << head;
    }
    auto reader = ReadBack(folder);
    for (int k = 0; k < 2; ++k)
    {
      ExpectSamePose(vtkAnimSegPoseSeries::GetPose(series, k),
        vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), k));
    }
  }
}

TEST(SeriesWriter, FilesDoNotDependOnTheThreadCount)
{
  TempDir dir;
  auto series = MakeSeries(5);
  for (int threads : { 1, 2, 3 })
  {
    vtkNew<vtkAnimSegSeriesWriter> writer;
    writer->SetInputData(series);
    writer->SetNumberOfThreads(threads);
    writer->SetFileName((dir / ("t" + std::to_string(threads))).c_str());
    std::string errors;
    ASSERT_TRUE(RunAlgorithm(writer, &errors)) << errors;
  }
  for (const std::string file : { "series.pvd", "frames/series_0000.vtp", "frames/series_0004.vtp" })
  {
    const std::string one = Slurp(dir / ("t1/" + file));
    EXPECT_FALSE(one.empty()) << file;
    EXPECT_TRUE(one == Slurp(dir / ("t2/" + file))) << file << " differs for 2 threads";
    EXPECT_TRUE(one == Slurp(dir / ("t3/" + file))) << file << " differs for 3 threads";
  }
}

TEST(SeriesWriter, RoundTripFromOBJFolder)
{
  TempDir dir;
  fs::create_directories(dir.Path / "in");
  for (int k : { 10, 9 })
  {
    std::ofstream out(dir / ("in/" + std::to_string(k) + ".obj"));
    out << "v 0.1 0.2 0.30000000000000004\nv 1 " << k << " 0\nv 0 1 1e-9\nv 2 2 2\n"
        << "f 1 2 3\nf 2 4 3\n";
  }
  auto first = ReadBack(dir / "in");
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputConnection(first->GetOutputPort(0));
  writer->SetRestPoseConnection(first->GetOutputPort(1));
  writer->SetFileName((dir / "out").c_str());
  std::string errors;
  ASSERT_TRUE(RunAlgorithm(writer, &errors)) << errors;
  auto second = ReadBack(dir / "out");
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(second->GetSeriesOutput()), 2);
  for (int k = 0; k < 2; ++k)
  {
    vtkPolyData* a = vtkAnimSegPoseSeries::GetPose(first->GetSeriesOutput(), k);
    vtkPolyData* b = vtkAnimSegPoseSeries::GetPose(second->GetSeriesOutput(), k);
    ExpectSamePose(a, b);
    EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(b, -1), static_cast<double>(k));
  }
  EXPECT_EQ(vtkAnimSegPoseSeries::GetPose(second->GetSeriesOutput(), 0)->GetPoint(0)[2],
    0.30000000000000004);
  ExpectSamePose(first->GetRestPoseOutput(), second->GetRestPoseOutput());
}

TEST(SeriesWriter, PartitionedCollectionAndTimesFallback)
{
  TempDir dir;
  auto series = MakeSeries(3, /*withTimes*/ false);
  vtkNew<vtkPartitionedDataSetCollection> collection;
  for (unsigned int k = 0; k < 3; ++k)
  {
    vtkNew<vtkPartitionedDataSet> part;
    part->SetPartition(0, vtkAnimSegPoseSeries::GetPose(series, k));
    collection->SetPartitionedDataSet(k, part);
  }
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputData(collection);
  writer->SetFileName((dir / "out").c_str());
  std::string errors;
  ASSERT_TRUE(RunAlgorithm(writer, &errors)) << errors;
  auto reader = ReadBack(dir / "out");
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(reader->GetSeriesOutput()), 3);
  for (int k = 0; k < 3; ++k)
  {
    vtkPolyData* b = vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), k);
    ExpectSamePose(vtkAnimSegPoseSeries::GetPose(series, k), b);
    EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(b, -1), static_cast<double>(k)); // index fallback
  }
  // No rest pose given: none written, the reader falls back to the first frame.
  EXPECT_FALSE(fs::exists(dir / "out/rest.vtp"));
  EXPECT_STREQ(reader->GetRestPoseSource(), "first frame");

  // Times that are not strictly increasing are replaced by the indices (with a warning).
  auto unordered = MakeSeries(3);
  vtkAnimSegPoseSeries::SetPoseTime(vtkAnimSegPoseSeries::GetPose(unordered, 2), 0.0);
  writer->SetInputData(unordered);
  std::string warnings;
  ASSERT_TRUE(RunAlgorithm(writer, &errors, &warnings)) << errors;
  EXPECT_TRUE(Contains(warnings, "not strictly increasing")) << warnings;
  reader = ReadBack(dir / "out");
  for (int k = 0; k < 3; ++k)
  {
    vtkPolyData* b = vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), k);
    EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(b, -1), static_cast<double>(k));
    EXPECT_EQ(b->GetPoint(0)[0], vtkAnimSegPoseSeries::GetPose(unordered, k)->GetPoint(0)[0]);
  }
}

TEST(SeriesWriter, ReplacesAnEarlierSeriesCompletely)
{
  TempDir dir;
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetFileName((dir / "out").c_str());
  writer->SetInputData(MakeSeries(5));
  writer->SetRestPoseData(MakeRest());
  ASSERT_TRUE(RunAlgorithm(writer));
  // A shorter series without a rest pose replaces it: no stale frame or rest file remains.
  vtkNew<vtkAnimSegSeriesWriter> second;
  second->SetFileName((dir / "out").c_str());
  second->SetInputData(MakeSeries(2));
  ASSERT_TRUE(RunAlgorithm(second));
  EXPECT_EQ(Entries(dir.Path), (std::vector<std::string>{ "out" }));
  EXPECT_EQ(Entries(dir.Path / "out"),
    (std::vector<std::string>{ ".animseg-manifest", "frames", "series.pvd" }));
  EXPECT_EQ(Entries(dir.Path / "out/frames").size(), 2u);
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(ReadBack(dir / "out")->GetSeriesOutput()), 2);
}

TEST(SeriesWriter, FailureMidWriteKeepsTheEarlierResult)
{
  TempDir dir;
  auto earlier = MakeSeries(4);
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetFileName((dir / "out").c_str());
  writer->SetInputData(earlier);
  ASSERT_TRUE(RunAlgorithm(writer));
  const auto before = Entries(dir.Path / "out/frames");

  // Fail after each possible number of files (poses, rest, .pvd).
  for (int failAfter = 0; failAfter <= 6; ++failAfter)
  {
    SCOPED_TRACE(failAfter);
    vtkNew<vtkAnimSegSeriesWriter> failing;
    failing->SetFileName((dir / "out").c_str());
    failing->SetInputData(MakeSeries(5));
    failing->SetRestPoseData(MakeRest());
    failing->SetTestingFailAfterFiles(failAfter);
    std::string errors;
    EXPECT_FALSE(RunAlgorithm(failing, &errors));
    EXPECT_TRUE(Contains(errors, "simulated failure")) << errors;
    EXPECT_EQ(std::string(failing->GetWrittenCollectionFileName()), "");
    // The earlier series is intact and nothing else was left beside it.
    EXPECT_EQ(Entries(dir.Path), (std::vector<std::string>{ "out" }));
    EXPECT_EQ(Entries(dir.Path / "out/frames"), before);
    auto reader = ReadBack(dir / "out");
    ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(reader->GetSeriesOutput()), 4);
    for (int k = 0; k < 4; ++k)
    {
      ExpectSamePose(vtkAnimSegPoseSeries::GetPose(earlier, k),
        vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), k));
    }
  }

  // A failed first write leaves nothing at all.
  vtkNew<vtkAnimSegSeriesWriter> fresh;
  fresh->SetFileName((dir / "new").c_str());
  fresh->SetInputData(MakeSeries(2));
  fresh->SetTestingFailAfterFiles(1);
  EXPECT_FALSE(RunAlgorithm(fresh));
  EXPECT_EQ(Entries(dir.Path), (std::vector<std::string>{ "out" }));
}

TEST(SeriesWriter, ErrorsLeaveNothingBehind)
{
  TempDir dir;
  std::string errors;
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputData(MakeSeries(2));

  // No target.
  EXPECT_FALSE(RunAlgorithm(writer, &errors));
  EXPECT_TRUE(Contains(errors, "no FileName")) << errors;

  // Parent folder missing; parent is a file.
  writer->SetFileName((dir / "no/such/out").c_str());
  EXPECT_FALSE(RunAlgorithm(writer, &errors));
  EXPECT_TRUE(Contains(errors, "does not exist") && Contains(errors, dir / "no/such")) << errors;
  {
    std::ofstream(dir / "plain") << "x";
  }
  writer->SetFileName((dir / "plain/out").c_str());
  EXPECT_FALSE(RunAlgorithm(writer, &errors));
  EXPECT_TRUE(Contains(errors, dir / "plain")) << errors;

  // The target is a file, or a folder that is not a series: never replaced.
  writer->SetFileName((dir / "plain").c_str());
  EXPECT_FALSE(RunAlgorithm(writer, &errors));
  EXPECT_TRUE(Contains(errors, "not a folder")) << errors;
  fs::create_directory(dir.Path / "precious");
  {
    std::ofstream(dir / "precious/notes.txt") << "keep me";
  }
  writer->SetFileName((dir / "precious").c_str());
  EXPECT_FALSE(RunAlgorithm(writer, &errors));
  EXPECT_TRUE(Contains(errors, "notes.txt") && Contains(errors, "not replacing")) << errors;
  EXPECT_EQ(Entries(dir.Path / "precious"), (std::vector<std::string>{ "notes.txt" }));

  // A bad series name; an empty series; a leaf that is not a vtkPolyData.
  writer->SetFileName((dir / "out").c_str());
  writer->SetSeriesName("../evil");
  EXPECT_FALSE(RunAlgorithm(writer, &errors));
  EXPECT_TRUE(Contains(errors, "SeriesName")) << errors;
  writer->SetSeriesName("series");
  vtkNew<vtkMultiBlockDataSet> empty;
  writer->SetInputData(empty);
  EXPECT_FALSE(RunAlgorithm(writer, &errors));
  EXPECT_TRUE(Contains(errors, "no poses")) << errors;
  vtkNew<vtkMultiBlockDataSet> mixed;
  mixed->SetBlock(0, vtkAnimSegPoseSeries::GetPose(MakeSeries(1), 0));
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 2, 2);
  mixed->SetBlock(1, image);
  writer->SetInputData(mixed);
  EXPECT_FALSE(RunAlgorithm(writer, &errors));
  EXPECT_TRUE(Contains(errors, "pose 1 is not a vtkPolyData")) << errors;

  // Nothing was created by any failed write.
  EXPECT_EQ(Entries(dir.Path), (std::vector<std::string>{ "plain", "precious" }));

  // An existing empty folder is a valid target.
  fs::create_directory(dir.Path / "emptydir");
  writer->SetInputData(MakeSeries(2));
  writer->SetFileName((dir / "emptydir/").c_str());
  ASSERT_TRUE(RunAlgorithm(writer, &errors)) << errors;
  EXPECT_TRUE(fs::exists(dir / "emptydir/series.pvd"));
  EXPECT_EQ(Entries(dir.Path), (std::vector<std::string>{ "emptydir", "plain", "precious" }));
}

TEST(SeriesWriter, RealHorseRoundTrip)
{
  const char* env = std::getenv("ANIMSEG_SHARED_DATA");
  const std::string data = env ? env : "";
  if (data.empty() || !fs::exists(data + "/horse-gallop/0001.obj"))
  {
    GTEST_SKIP() << "shared data absent (ANIMSEG_SHARED_DATA/horse-gallop)";
  }
  TempDir dir;
  auto first = ReadBack(data + "/horse-gallop");
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputData(first->GetSeriesOutput());
  writer->SetRestPoseData(first->GetRestPoseOutput());
  writer->SetFileName((dir / "horse").c_str());
  writer->SetSeriesName("horse");
  std::string errors;
  ASSERT_TRUE(RunAlgorithm(writer, &errors)) << errors;
  auto second = ReadBack(dir / "horse");
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(second->GetSeriesOutput()), 48);
  for (int k = 0; k < 48; k += 47)
  {
    ExpectSamePose(vtkAnimSegPoseSeries::GetPose(first->GetSeriesOutput(), k),
      vtkAnimSegPoseSeries::GetPose(second->GetSeriesOutput(), k));
  }
  EXPECT_EQ(std::string(second->GetRestPoseSource()), dir / "horse/rest.vtp");
  ExpectSamePose(first->GetRestPoseOutput(), second->GetRestPoseOutput());
}

//------------------------------------------------------------------------------
// Streaming: the poses come one per update from a streaming producer.
using animseg_test::PoseStreamer;

TEST(SeriesWriter, StreamedWriteMakesTheSameFiles)
{
  TempDir dir;
  auto series = MakeSeries(5);
  auto rest = MakeRest();
  vtkNew<vtkAnimSegSeriesWriter> memory;
  memory->SetInputData(series);
  memory->SetRestPoseData(rest);
  memory->SetFileName((dir / "memory").c_str());
  std::string errors;
  ASSERT_TRUE(RunAlgorithm(memory, &errors)) << errors;

  vtkNew<PoseStreamer> streamer;
  streamer->Series = series;
  vtkNew<vtkAnimSegSeriesWriter> streamed;
  streamed->SetInputConnection(streamer->GetOutputPort());
  streamed->SetRestPoseData(rest);
  streamed->SetFileName((dir / "streamed").c_str());
  ASSERT_TRUE(RunAlgorithm(streamed, &errors)) << errors;
  EXPECT_EQ(streamer->PosesMade, (std::vector<int>{ 0, 1, 2, 3, 4 })); // one pose per update
  EXPECT_EQ(std::string(streamed->GetWrittenCollectionFileName()), dir / "streamed/series.pvd");
  const auto files = FolderFiles(dir.Path / "memory");
  EXPECT_EQ(files.size(), 8u); // 5 frames, rest.vtp, series.pvd, the manifest
  EXPECT_TRUE(files == FolderFiles(dir.Path / "streamed"));
  EXPECT_EQ(Entries(dir.Path), (std::vector<std::string>{ "memory", "streamed" }));

  // A second write streams again and replaces the first.
  ASSERT_TRUE(RunAlgorithm(streamed, &errors)) << errors;
  EXPECT_EQ(streamer->PosesMade.size(), 10u);
  EXPECT_TRUE(files == FolderFiles(dir.Path / "streamed"));
  EXPECT_EQ(Entries(dir.Path), (std::vector<std::string>{ "memory", "streamed" }));
}

TEST(SeriesWriter, StreamedSyntheticAnimationReadsBackAsTheWholeSeries)
{
  TempDir dir;
  auto makeSource = [](bool stream) {
    auto source = vtkSmartPointer<vtkAnimSegSyntheticAnimationSource>::New();
    source->SetNumberOfPoses(6);
    source->SetResolution(8);
    source->SetNoiseAmplitude(0.01);
    source->SetStreamPoses(stream);
    return source;
  };
  auto whole = makeSource(false);
  auto streamedSource = makeSource(true);
  int executions = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&executions);
  counter->SetCallback([](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  streamedSource->AddObserver(vtkCommand::EndEvent, counter);
  std::string errors;
  for (auto* source : { whole.Get(), streamedSource.Get() })
  {
    vtkNew<vtkAnimSegSeriesWriter> writer;
    writer->SetInputConnection(source->GetOutputPort(0));
    writer->SetRestPoseConnection(source->GetRestPoseOutputPort());
    writer->SetFileName((dir / (source == whole ? "memory" : "streamed")).c_str());
    writer->SetSeriesName("synthetic");
    ASSERT_TRUE(RunAlgorithm(writer, &errors)) << errors;
  }
  EXPECT_EQ(executions, 6); // one per pose, the rest pose made with the first
  EXPECT_TRUE(FolderFiles(dir.Path / "memory") == FolderFiles(dir.Path / "streamed"));

  auto reader = ReadBack(dir / "streamed/synthetic.pvd");
  vtkMultiBlockDataSet* back = reader->GetSeriesOutput();
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(back), 6);
  for (int k = 0; k < 6; ++k)
  {
    vtkPolyData* original = vtkAnimSegPoseSeries::GetPose(whole->GetOutput(), k);
    ExpectSamePose(original, vtkAnimSegPoseSeries::GetPose(back, k));
    EXPECT_EQ(vtkAnimSegPoseSeries::GetPoseTime(vtkAnimSegPoseSeries::GetPose(back, k), -1), k);
  }
  ExpectSamePose(whole->GetRestPoseOutput(), reader->GetRestPoseOutput());
}

TEST(SeriesWriter, FramesWithoutCellsLeaveTheTrianglesToTheRestPose)
{
  TempDir dir;
  auto series = MakeSeries(3);
  auto rest = MakeRest();
  vtkNew<PoseStreamer> streamer;
  streamer->Series = series;
  std::string errors;
  for (const std::string mode : { "memory", "streamed" })
  {
    vtkNew<vtkAnimSegSeriesWriter> writer;
    if (mode == "memory")
    {
      writer->SetInputData(series);
    }
    else
    {
      writer->SetInputConnection(streamer->GetOutputPort());
    }
    writer->SetRestPoseData(rest);
    writer->WriteFrameCellsOff();
    writer->SetFileName((dir / mode).c_str());
    ASSERT_TRUE(RunAlgorithm(writer, &errors)) << errors;
  }
  EXPECT_TRUE(FolderFiles(dir.Path / "memory") == FolderFiles(dir.Path / "streamed"));
  for (int k = 0; k < 3; ++k)
  {
    vtkPolyData* original = vtkAnimSegPoseSeries::GetPose(series, k);
    char name[64];
    std::snprintf(name, sizeof(name), "streamed/frames/series_%04d.vtp", k);
    auto frame = ReadVTP(dir / name);
    ASSERT_EQ(frame->GetNumberOfPoints(), 12);
    EXPECT_EQ(frame->GetNumberOfCells(), 0);
    EXPECT_EQ(frame->GetPoints()->GetDataType(), VTK_DOUBLE);
    for (vtkIdType v = 0; v < 12; ++v)
    {
      double p[3], q[3];
      original->GetPoint(v, p);
      frame->GetPoint(v, q);
      ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << "vertex " << v;
    }
    ExpectSameArrays(original->GetPointData(), frame->GetPointData(), {});
    ExpectSameArrays(original->GetFieldData(), frame->GetFieldData(), {});
  }
  auto restBack = ReadVTP(dir / "streamed/rest.vtp");
  EXPECT_EQ(Connectivity(restBack), Connectivity(vtkAnimSegPoseSeries::GetPose(series, 0)));
  EXPECT_EQ(restBack->GetNumberOfPolys(), 12);

  // Without a rest pose, or with one of other triangles, nothing is written.
  auto otherRest = MakeRest();
  vtkNew<vtkCellArray> fewer;
  const vtkIdType triangle[3] = { 0, 1, 5 };
  fewer->InsertNextCell(3, triangle);
  otherRest->SetPolys(fewer);
  for (const std::string mode : { "memory", "streamed" })
  {
    for (vtkPolyData* badRest : { static_cast<vtkPolyData*>(nullptr), otherRest.Get() })
    {
      SCOPED_TRACE(mode + (badRest ? " other triangles" : " no rest pose"));
      vtkNew<vtkAnimSegSeriesWriter> writer;
      if (mode == "memory")
      {
        writer->SetInputData(series);
      }
      else
      {
        writer->SetInputConnection(streamer->GetOutputPort());
      }
      writer->SetRestPoseData(badRest);
      writer->WriteFrameCellsOff();
      writer->SetFileName((dir / "bad").c_str());
      EXPECT_FALSE(RunAlgorithm(writer, &errors));
      EXPECT_TRUE(Contains(errors, "WriteFrameCells is off")) << errors;
      EXPECT_TRUE(Contains(errors, badRest ? "rest pose" : "rest pose (input port 1) is needed"))
        << errors;
      EXPECT_EQ(Entries(dir.Path), (std::vector<std::string>{ "memory", "streamed" }));
    }
  }
}

TEST(SeriesWriter, PointPrecision)
{
  TempDir dir;
  auto series = MakeSeries(2); // double points
  auto rest = MakeRest();
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputData(series);
  writer->SetRestPoseData(rest);
  writer->SetPointPrecisionToFloat();
  writer->SetFileName((dir / "float").c_str());
  std::string errors;
  ASSERT_TRUE(RunAlgorithm(writer, &errors)) << errors;
  auto expectFloatOf = [](vtkPolyData* original, vtkPolyData* written) {
    ASSERT_EQ(written->GetPoints()->GetDataType(), VTK_FLOAT);
    ASSERT_EQ(written->GetNumberOfPoints(), original->GetNumberOfPoints());
    for (vtkIdType v = 0; v < original->GetNumberOfPoints(); ++v)
    {
      double p[3], q[3];
      original->GetPoint(v, p);
      written->GetPoint(v, q);
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_EQ(q[c], static_cast<double>(static_cast<float>(p[c]))) << "vertex " << v;
      }
    }
    EXPECT_EQ(Connectivity(written), Connectivity(original));
  };
  expectFloatOf(vtkAnimSegPoseSeries::GetPose(series, 1), ReadVTP(dir / "float/frames/series_0001.vtp"));
  expectFloatOf(rest, ReadVTP(dir / "float/rest.vtp"));
  // The caller's data keeps its precision.
  EXPECT_EQ(vtkAnimSegPoseSeries::GetPose(series, 1)->GetPoints()->GetDataType(), VTK_DOUBLE);

  // DOUBLE widens float32 points exactly; KEEP keeps them.
  auto reader = ReadBack(dir / "float");
  for (int precision : { vtkAnimSegSeriesWriter::DOUBLE, vtkAnimSegSeriesWriter::KEEP })
  {
    vtkNew<vtkAnimSegSeriesWriter> again;
    again->SetInputData(reader->GetSeriesOutput());
    again->SetPointPrecision(precision);
    again->SetFileName((dir / ("p" + std::to_string(precision))).c_str());
    ASSERT_TRUE(RunAlgorithm(again, &errors)) << errors;
    auto frame = ReadVTP(dir / ("p" + std::to_string(precision) + "/frames/series_0001.vtp"));
    EXPECT_EQ(frame->GetPoints()->GetDataType(),
      precision == vtkAnimSegSeriesWriter::DOUBLE ? VTK_DOUBLE : VTK_FLOAT);
    for (vtkIdType v = 0; v < 12; ++v)
    {
      double p[3], q[3];
      vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), 1)->GetPoint(v, p);
      frame->GetPoint(v, q);
      ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << "vertex " << v;
    }
  }
}

TEST(SeriesWriter, FailedStreamedWriteKeepsTheEarlierResult)
{
  TempDir dir;
  auto earlier = MakeSeries(4);
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetFileName((dir / "out").c_str());
  writer->SetInputData(earlier);
  ASSERT_TRUE(RunAlgorithm(writer));
  const auto before = FolderFiles(dir.Path / "out");

  vtkNew<PoseStreamer> streamer;
  streamer->Series = MakeSeries(5);
  std::string errors;
  auto expectEarlierIntact = [&]() {
    EXPECT_EQ(Entries(dir.Path), (std::vector<std::string>{ "out" }));
    EXPECT_TRUE(FolderFiles(dir.Path / "out") == before);
  };
  // The testing hook after each possible number of files (poses, rest, .pvd).
  for (int failAfter = 0; failAfter <= 6; ++failAfter)
  {
    SCOPED_TRACE(failAfter);
    vtkNew<vtkAnimSegSeriesWriter> failing;
    failing->SetFileName((dir / "out").c_str());
    failing->SetInputConnection(streamer->GetOutputPort());
    failing->SetRestPoseData(MakeRest());
    failing->SetTestingFailAfterFiles(failAfter);
    EXPECT_FALSE(RunAlgorithm(failing, &errors));
    EXPECT_TRUE(Contains(errors, "simulated failure")) << errors;
    EXPECT_EQ(std::string(failing->GetWrittenCollectionFileName()), "");
    expectEarlierIntact();
  }

  // The input failing at pose 2 ends the write there (no endless loop), and reports it.
  vtkNew<animseg_test::MessageCollector> quiet;
  streamer->AddObserver(vtkCommand::ErrorEvent, quiet);
  streamer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  streamer->FailAtPose = 2;
  streamer->PosesMade.clear();
  streamer->Modified();
  vtkNew<vtkAnimSegSeriesWriter> broken;
  broken->SetFileName((dir / "out").c_str());
  broken->SetInputConnection(streamer->GetOutputPort());
  EXPECT_FALSE(RunAlgorithm(broken, &errors));
  EXPECT_TRUE(Contains(errors, "failed to produce pose 2 of 5")) << errors;
  EXPECT_EQ(streamer->PosesMade, (std::vector<int>{ 0, 1, 2 }));
  expectEarlierIntact();
  // ... also at the first pose, and for a new folder.
  streamer->FailAtPose = 0;
  streamer->Modified();
  broken->SetFileName((dir / "new").c_str());
  EXPECT_FALSE(RunAlgorithm(broken, &errors));
  EXPECT_TRUE(Contains(errors, "nothing was written")) << errors;
  expectEarlierIntact();
  // After a failure the writer streams again from the first pose.
  streamer->FailAtPose = -1;
  streamer->PosesMade.clear();
  streamer->Modified();
  ASSERT_TRUE(RunAlgorithm(broken, &errors)) << errors;
  EXPECT_EQ(streamer->PosesMade, (std::vector<int>{ 0, 1, 2, 3, 4 }));
  EXPECT_EQ(Entries(dir.Path), (std::vector<std::string>{ "new", "out" }));

  // An input that brings more than one pose per update is refused.
  streamer->WholeSeriesPerUpdate = true;
  streamer->Modified();
  broken->SetFileName((dir / "other").c_str());
  EXPECT_FALSE(RunAlgorithm(broken, &errors));
  EXPECT_TRUE(Contains(errors, "one vtkPolyData pose per update, not 5 leaves")) << errors;
  EXPECT_EQ(Entries(dir.Path), (std::vector<std::string>{ "new", "out" }));
}

TEST(SeriesWriter, AnInputThatFailsWritesNothing)
{
  TempDir dir;
  vtkNew<vtkAnimSegSequenceReader> missing;
  missing->SetFileName((dir / "no-such-animation").c_str());
  vtkNew<animseg_test::MessageCollector> quiet;
  missing->AddObserver(vtkCommand::ErrorEvent, quiet);
  missing->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputConnection(missing->GetOutputPort());
  writer->SetFileName((dir / "out").c_str());
  std::string errors;
  EXPECT_FALSE(RunAlgorithm(writer, &errors));
  EXPECT_TRUE(Contains(errors, "nothing was written") && Contains(errors, "the series")) << errors;
  EXPECT_TRUE(Entries(dir.Path).empty());
}

//------------------------------------------------------------------------------
// Safety: never delete or overwrite what AnimSeg did not write.
namespace
{
/// Writes `poses` poses (and a rest pose) to `folder`; the writer's errors in `errors`.
bool WriteSeriesTo(const std::string& folder, int poses = 3, std::string* errors = nullptr,
  vtkDataObject* series = nullptr)
{
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputData(series ? series : MakeSeries(poses).GetPointer());
  writer->SetRestPoseData(MakeRest());
  writer->SetFileName(folder.c_str());
  return RunAlgorithm(writer, errors);
}

/// The lines of the manifest of `folder` after its first.
std::set<std::string> ManifestEntries(const fs::path& folder, std::string* firstLine = nullptr)
{
  std::ifstream in(folder / ".animseg-manifest");
  std::string line;
  std::getline(in, line);
  if (firstLine)
  {
    *firstLine = line;
  }
  std::set<std::string> entries;
  while (std::getline(in, line))
  {
    entries.insert(line);
  }
  return entries;
}

/// A process id that no running process has (beyond pid_max).
long DeadProcessId()
{
  long maximum = 4194304;
  std::ifstream("/proc/sys/kernel/pid_max") >> maximum;
  return maximum + 1;
}

/// Every entry of the tree `dir` (files with their bytes, folders and links by name).
std::map<std::string, std::string> Tree(const fs::path& dir)
{
  std::map<std::string, std::string> tree;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
  {
    const std::string name = fs::relative(entry.path(), dir).string();
    tree[name] = entry.is_symlink() ? "link" : entry.is_directory() ? "folder"
                                                                     : Slurp(entry.path().string());
  }
  return tree;
}
} // namespace

TEST(SeriesWriterSafety, TheManifestListsEveryFileWritten)
{
  TempDir dir;
  std::string errors;
  ASSERT_TRUE(WriteSeriesTo(dir / "out", 3, &errors)) << errors;
  std::string first;
  const std::set<std::string> listed = ManifestEntries(dir.Path / "out", &first);
  EXPECT_EQ(first.rfind("# AnimSeg output manifest", 0), 0u) << first;
  std::set<std::string> files;
  for (const auto& entry : FolderFiles(dir.Path / "out"))
  {
    files.insert(entry.first);
  }
  files.erase(".animseg-manifest");
  EXPECT_EQ(listed, files);
  EXPECT_EQ(listed.size(), 5u); // 3 frames, rest.vtp, series.pvd
}

TEST(SeriesWriterSafety, AForeignFileAnywhereIsRefusedAndUntouched)
{
  for (const std::string foreign : { "notes.txt", "frames/thesis.tex", "mine/deep/data.bin",
         "frames/series_0000.vtp.bak", "mine/" })
  {
    SCOPED_TRACE(foreign);
    TempDir dir;
    ASSERT_TRUE(WriteSeriesTo(dir / "out"));
    const fs::path path = dir.Path / "out" / foreign;
    fs::create_directories(foreign.back() == '/' ? path : path.parent_path());
    if (foreign.back() != '/')
    {
      std::ofstream(path) << "not AnimSeg's";
    }
    const auto before = Tree(dir.Path);
    std::string errors;
    EXPECT_FALSE(WriteSeriesTo(dir / "out", 2, &errors));
    // One line (VTK puts "ERROR: In file, line N\nvtkClass (0x...): " before it).
    const size_t start = errors.find("): ") + 3;
    const std::string message = errors.substr(start, errors.find('\n', start) - start);
    EXPECT_TRUE(Contains(message, (dir.Path / "out" / foreign).string()) &&
      Contains(message, "AnimSeg did not write")) << errors;
    EXPECT_EQ(Tree(dir.Path), before); // nothing touched, nothing left beside
  }
  // A symbolic link inside is foreign too (its target is never followed).
  TempDir dir;
  ASSERT_TRUE(WriteSeriesTo(dir / "out"));
  std::ofstream(dir / "precious.txt") << "keep";
  fs::create_symlink(dir.Path / "precious.txt", dir.Path / "out/frames/link.vtp");
  std::string errors;
  EXPECT_FALSE(WriteSeriesTo(dir / "out", 2, &errors));
  EXPECT_TRUE(Contains(errors, "link.vtp")) << errors;
  EXPECT_EQ(Slurp(dir / "precious.txt"), "keep");
}

TEST(SeriesWriterSafety, AFolderWithoutManifestIsRefused)
{
  TempDir dir;
  ASSERT_TRUE(WriteSeriesTo(dir / "legacy"));
  fs::remove(dir.Path / "legacy/.animseg-manifest"); // what an older writer left
  const auto before = Tree(dir.Path);
  std::string errors;
  EXPECT_FALSE(WriteSeriesTo(dir / "legacy", 2, &errors));
  EXPECT_TRUE(Contains(errors, "no AnimSeg manifest") &&
    Contains(errors, "remove the folder or choose another")) << errors;
  EXPECT_EQ(Tree(dir.Path), before);
  // A manifest that is not AnimSeg's does not make a folder AnimSeg's.
  std::ofstream(dir / "legacy/.animseg-manifest") << "series.pvd\n";
  EXPECT_FALSE(WriteSeriesTo(dir / "legacy", 2, &errors));
  EXPECT_TRUE(Contains(errors, "is not an AnimSeg manifest")) << errors;
  // Nor does one that lists a path outside the folder.
  std::ofstream(dir / "legacy/.animseg-manifest") << "# AnimSeg output manifest\n../x\n";
  EXPECT_FALSE(WriteSeriesTo(dir / "legacy", 2, &errors));
  EXPECT_TRUE(Contains(errors, "not a file inside the folder")) << errors;
}

TEST(SeriesWriterSafety, AnOutputTouchingAnInputIsRefused)
{
  TempDir dir;
  ASSERT_TRUE(WriteSeriesTo(dir / "in", 3));
  fs::create_directory(dir.Path / "parent");
  fs::create_symlink(dir.Path / "in", dir.Path / "alias");
  auto reader = ReadBack(dir / "in"); // poses carry their files: in/frames/series_000k.vtp
  const auto before = Tree(dir.Path / "in");
  const std::vector<std::pair<std::string, std::string>> cases = {
    { dir / "in", "contains the input folder" },
    { dir / "in/frames", "is the input folder" },
    { dir / "in/frames/sub", "lies inside the input folder" },
    { dir / "in/frames/series_0001.vtp", "is the input file" },
    { dir / "alias", "contains the input folder" },
    { dir / "parent/../in", "contains the input folder" },
  };
  for (const auto& c : cases)
  {
    SCOPED_TRACE(c.first);
    std::string errors;
    EXPECT_FALSE(WriteSeriesTo(c.first, 3, &errors, reader->GetSeriesOutput()));
    EXPECT_TRUE(Contains(errors, c.second)) << errors;
    EXPECT_EQ(Tree(dir.Path / "in"), before);
  }
  // The whole parent contains the inputs too.
  std::string errors;
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputData(reader->GetSeriesOutput());
  writer->SetFileName(dir.Path.string().c_str());
  EXPECT_FALSE(RunAlgorithm(writer, &errors));
  EXPECT_TRUE(Contains(errors, "contains the input")) << errors;
  // The rest pose's file counts as well (its folder does not).
  vtkNew<vtkAnimSegSeriesWriter> restOnly;
  restOnly->SetInputData(MakeSeries(2));
  restOnly->SetRestPoseData(reader->GetRestPoseOutput());
  restOnly->SetFileName((dir / "in").c_str());
  EXPECT_FALSE(RunAlgorithm(restOnly, &errors));
  EXPECT_TRUE(Contains(errors, "contains the input '" + dir / "in/rest.vtp")) << errors;
  restOnly->SetFileName((dir / "beside").c_str());
  EXPECT_TRUE(RunAlgorithm(restOnly, &errors)) << errors;
  // Streamed poses are checked as they come.
  vtkNew<PoseStreamer> streamer;
  streamer->Series = reader->GetSeriesOutput();
  vtkNew<vtkAnimSegSeriesWriter> streamed;
  streamed->SetInputConnection(streamer->GetOutputPort());
  streamed->SetFileName((dir / "in").c_str());
  EXPECT_FALSE(RunAlgorithm(streamed, &errors));
  EXPECT_TRUE(Contains(errors, "contains the input")) << errors;
  EXPECT_EQ(Tree(dir.Path / "in"), before);
}

TEST(SeriesWriterSafety, LeftoversOfAKilledRunAreRemovedByTheNextWrite)
{
  TempDir dir;
  const std::string dead = std::to_string(DeadProcessId());
  // What a killed write leaves: a staged folder with its manifest and part of its files, and an
  // earlier output moved aside.
  const fs::path staged = dir.Path / (".out.tmp-" + dead + "-5f-0");
  fs::create_directories(staged / "frames");
  AnimSegOutput::StartManifest(staged.string());
  AnimSegOutput::AppendToManifest(
    staged.string(), { "frames/series_0000.vtp", "frames/series_0001.vtp", "series.pvd" });
  std::ofstream(staged / "frames/series_0000.vtp") << "partial";
  ASSERT_TRUE(WriteSeriesTo((dir.Path / (".out.old-" + dead + "-5f-1")).string()));
  // Not removed: a leftover holding a foreign file, one of a running process, another target's.
  const fs::path foreign = dir.Path / (".out.tmp-" + dead + "-60-2");
  fs::create_directories(foreign);
  AnimSegOutput::StartManifest(foreign.string());
  std::ofstream(foreign / "mine.txt") << "keep";
  const fs::path running = dir.Path / (".out.tmp-" + std::to_string(::getppid()) + "-61-3");
  fs::create_directories(running);
  AnimSegOutput::StartManifest(running.string());
  const fs::path other = dir.Path / (".other.tmp-" + dead + "-62-4");
  fs::create_directories(other);
  AnimSegOutput::StartManifest(other.string());

  std::string errors;
  ASSERT_TRUE(WriteSeriesTo(dir / "out", 2, &errors)) << errors;
  std::vector<std::string> kept = { foreign.filename().string(), running.filename().string(),
    other.filename().string(), "out" };
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(Entries(dir.Path), kept);
  EXPECT_EQ(Slurp((foreign / "mine.txt").string()), "keep");
}

TEST(SeriesWriterSafety, AnInterruptedWriteLeavesNoTemporary)
{
  // What the command line's signal thread does (CliInterrupts.h), done mid-write by an observer.
  for (const bool replacing : { false, true })
  {
    SCOPED_TRACE(replacing);
    TempDir dir;
    if (replacing)
    {
      ASSERT_TRUE(WriteSeriesTo(dir / "out", 4));
    }
    const auto before = replacing ? Tree(dir.Path) : std::map<std::string, std::string>();
    vtkNew<vtkAnimSegSeriesWriter> writer;
    writer->SetInputData(MakeSeries(6));
    writer->SetNumberOfThreads(1);
    writer->SetFileName((dir / "out").c_str());
    int removed = -1;
    std::vector<std::string> seen;
    vtkNew<vtkCallbackCommand> interrupt;
    struct State
    {
      int* Removed;
      std::vector<std::string>* Seen;
      fs::path Dir;
    } state{ &removed, &seen, dir.Path };
    interrupt->SetClientData(&state);
    interrupt->SetCallback([](vtkObject*, unsigned long, void* data, void* progress) {
      auto* s = static_cast<State*>(data);
      const double done = *static_cast<double*>(progress);
      if (*s->Removed < 0 && done > 0.0 && done < 0.9) // after a first frame, before the .pvd
      {
        *s->Seen = Entries(s->Dir);
        *s->Removed = AnimSegOutput::RemoveRegisteredTemporaries();
      }
    });
    writer->AddObserver(vtkCommand::ProgressEvent, interrupt);
    std::string errors;
    EXPECT_FALSE(RunAlgorithm(writer, &errors));
    EXPECT_EQ(removed, 1);
    EXPECT_EQ(seen.size(), replacing ? 2u : 1u); // the staged folder existed
    if (replacing)
    {
      EXPECT_EQ(Tree(dir.Path), before);
    }
    else
    {
      EXPECT_TRUE(Entries(dir.Path).empty());
    }
  }
}
