// vtkAnimSegStreamedSegmentation: the segmentation of a series read one pose at a time equals the
// in-memory segmentation of the whole series, for both methods.
#include "FilterTestUtilities.h"
#include "SeriesTestUtilities.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkAnimSegSeriesWriter.h"
#include "vtkAnimSegStreamedSegmentation.h"
#include "vtkAnimSegSyntheticAnimationSource.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTrivialProducer.h"

#include "animseg/MethodSettings.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using animseg_test::MessageCollector;
using animseg_test::TempDir;

struct Settings
{
  int Method = vtkAnimSegSegmentation::DEFAULT;
  int Segments = 10;
  int Threads = 2;
  double VertexTreeMemoryLimit = -1.0; ///< < 0: the filters' default
};

/// SegmentId of the in-memory segmentation of the whole series at `path`.
animseg::Labels InMemory(const std::string& path, const Settings& settings)
{
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkAnimSegSegmentation> segmentation;
  segmentation->SetInputConnection(0, reader->GetOutputPort(0));
  segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
  segmentation->SetMethod(settings.Method);
  segmentation->SetNumberOfSegments(settings.Segments);
  segmentation->SetNumberOfThreads(settings.Threads);
  if (settings.VertexTreeMemoryLimit >= 0.0)
  {
    segmentation->SetVertexTreeMemoryLimit(settings.VertexTreeMemoryLimit);
  }
  segmentation->Update();
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(segmentation->GetOutputDataObject(0), 0);
  vtkDataArray* array = pose ? pose->GetPointData()->GetArray("SegmentId") : nullptr;
  return array ? vtkAnimSegEigen::ToLabels(array) : animseg::Labels();
}

/// SegmentId of the streamed segmentation of the series at `path`, and the filter's messages.
animseg::Labels Streamed(const std::string& path, const Settings& settings,
  std::string* messages = nullptr, bool stream = true, int* posesDone = nullptr)
{
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetStreamPoses(stream);
  vtkNew<vtkAnimSegStreamedSegmentation> segmentation;
  segmentation->SetInputConnection(0, reader->GetOutputPort(0));
  segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
  segmentation->SetMethod(settings.Method);
  segmentation->SetNumberOfSegments(settings.Segments);
  segmentation->SetNumberOfThreads(settings.Threads);
  if (settings.VertexTreeMemoryLimit >= 0.0)
  {
    segmentation->SetVertexTreeMemoryLimit(settings.VertexTreeMemoryLimit);
  }
  vtkNew<MessageCollector> collector;
  segmentation->AddObserver(vtkCommand::ErrorEvent, collector);
  segmentation->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, collector);
  segmentation->Update();
  if (messages)
  {
    *messages = collector->Text;
  }
  if (posesDone)
  {
    *posesDone = segmentation->GetNumberOfPosesDone();
  }
  vtkDataArray* array = segmentation->GetOutput()->GetPointData()->GetArray("SegmentId");
  return array ? vtkAnimSegEigen::ToLabels(array) : animseg::Labels();
}

/// The synthetic animation written as a series with its rest pose.
void WriteSynthetic(const std::string& folder, int poses)
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->SetNumberOfPoses(poses);
  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputConnection(0, source->GetOutputPort(0));
  writer->SetInputConnection(1, source->GetOutputPort(1));
  writer->SetFileName(folder.c_str());
  ASSERT_EQ(writer->Write(), 1);
}

/// The errors of the in-memory segmentation of the series at `path`.
std::string InMemoryErrors(const std::string& path, const Settings& settings)
{
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkAnimSegSegmentation> segmentation;
  segmentation->SetInputConnection(0, reader->GetOutputPort(0));
  segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
  segmentation->SetMethod(settings.Method);
  segmentation->SetNumberOfSegments(settings.Segments);
  vtkNew<MessageCollector> collector;
  segmentation->AddObserver(vtkCommand::ErrorEvent, collector);
  segmentation->Update();
  return collector->Text;
}

/// Six OBJ frames of a 6 by 6 grid whose right half bends; `farVertex` adds a vertex 1e7 away
/// (one triangle reaches it), `collapseFrame` >= 0 moves vertex 7 onto vertex 8 in that frame.
void WriteBendingGrid(const std::string& folder, bool farVertex, int collapseFrame)
{
  fs::create_directories(folder);
  for (int k = 0; k < 6; ++k)
  {
    std::ostringstream obj;
    obj.precision(17);
    std::vector<std::array<double, 3>> points;
    for (int j = 0; j < 6; ++j)
    {
      for (int i = 0; i < 6; ++i)
      {
        const double x = i / 5.0, angle = x > 0.5 ? 0.3 * k : 0.0;
        points.push_back({ x > 0.5 ? 0.5 + (x - 0.5) * std::cos(angle) : x, j / 5.0,
          x > 0.5 ? (x - 0.5) * std::sin(angle) : 0.0 });
      }
    }
    if (k == collapseFrame)
    {
      points[7] = points[8];
    }
    if (farVertex)
    {
      points.push_back({ 1e7, 1e7, 3e6 });
    }
    for (const auto& p : points)
    {
      obj << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    }
    for (int j = 0; j < 5; ++j)
    {
      for (int i = 0; i < 5; ++i)
      {
        const int a = j * 6 + i + 1, b = a + 1, c = a + 6, d = c + 1;
        obj << "f " << a << " " << b << " " << d << "\nf " << a << " " << d << " " << c << "\n";
      }
    }
    if (farVertex)
    {
      obj << "f 5 6 37\n";
    }
    std::ofstream((fs::path(folder) / ("0" + std::to_string(k + 1) + ".obj")).string()) << obj.str();
  }
}

/// The part of `messages` from "pose " to "has zero area" (empty when absent).
std::string ZeroAreaFault(const std::string& messages)
{
  const size_t end = messages.find("has zero area");
  const size_t start = end == std::string::npos ? end : messages.rfind("pose ", end);
  return start == std::string::npos ? std::string() : messages.substr(start, end - start);
}

std::string SharedAnimation(const std::string& name)
{
  const char* env = std::getenv("ANIMSEG_SHARED_DATA");
  const std::string path = std::string(env ? env : "") + "/" + name;
  return (env && *env && fs::exists(path)) ? path : std::string();
}
} // namespace

TEST(StreamedSegmentation, EqualsTheInMemorySegmentationForBothMethods)
{
  TempDir dir("animseg-streamed-");
  WriteSynthetic(dir / "series", 12);
  for (const int method : { vtkAnimSegSegmentation::DEFAULT, vtkAnimSegSegmentation::FAITHFUL })
  {
    for (const int threads : { 1, 2 })
    {
      Settings settings;
      settings.Method = method;
      settings.Threads = threads;
      const animseg::Labels expected = InMemory(dir / "series", settings);
      ASSERT_GT(expected.size(), 0);
      int done = 0;
      std::string messages;
      const animseg::Labels streamed = Streamed(dir / "series", settings, &messages, true, &done);
      EXPECT_EQ(messages, "");
      EXPECT_EQ(done, 12);
      ASSERT_EQ(streamed.size(), expected.size()) << "method " << method;
      EXPECT_TRUE(streamed == expected) << "method " << method << ", " << threads << " threads";
    }
  }
}

TEST(StreamedSegmentation, ReportsTheCountsInTheOutput)
{
  TempDir dir("animseg-streamed-");
  WriteSynthetic(dir / "series", 6);
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName((dir / "series").c_str());
  reader->StreamPosesOn();
  vtkNew<vtkAnimSegStreamedSegmentation> segmentation;
  segmentation->SetInputConnection(0, reader->GetOutputPort(0));
  segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
  segmentation->SetMethodToFaithful();
  segmentation->SetNumberOfSegments(0);
  segmentation->SetH(0.05);
  segmentation->Update();
  vtkPolyData* output = segmentation->GetOutput();
  ASSERT_NE(output->GetPointData()->GetArray("SegmentId"), nullptr);
  EXPECT_EQ(output->GetNumberOfPoints(), reader->GetRestPoseOutput()->GetNumberOfPoints());
  EXPECT_EQ(segmentation->GetUsedH(), 0.05);
  EXPECT_GT(segmentation->GetReachedSegments(), 1);
  EXPECT_GE(segmentation->GetNumberOfOverSegments(), segmentation->GetReachedSegments());
  EXPECT_EQ(output->GetFieldData()->GetArray("NumberOfPoses")->GetTuple1(0), 6.0);
  EXPECT_EQ(output->GetFieldData()->GetArray("NumberOfSegments")->GetTuple1(0),
    segmentation->GetReachedSegments());
  // The caller's rest pose is not modified.
  EXPECT_EQ(reader->GetRestPoseOutput()->GetPointData()->GetArray("SegmentId"), nullptr);
  // A second update of the unchanged pipeline does not execute again.
  const vtkMTimeType before = output->GetMTime();
  segmentation->Update();
  EXPECT_EQ(segmentation->GetOutput()->GetMTime(), before);
}

TEST(StreamedSegmentation, AnInputThatDoesNotStreamIsAnError)
{
  TempDir dir("animseg-streamed-");
  WriteSynthetic(dir / "series", 4);
  std::string messages;
  const animseg::Labels labels = Streamed(dir / "series", Settings(), &messages, false);
  EXPECT_EQ(labels.size(), 0);
  EXPECT_NE(messages.find("does not stream its poses"), std::string::npos) << messages;
}

TEST(StreamedSegmentation, APoseTheInputFailsToMakeEndsTheExecution)
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->SetNumberOfPoses(6);
  source->Update();
  vtkNew<animseg_test::PoseStreamer> streamer;
  streamer->Series = source->GetOutputDataObject(0);
  vtkNew<vtkTrivialProducer> rest;
  rest->SetOutput(source->GetRestPoseOutput());
  for (const int method : { vtkAnimSegSegmentation::DEFAULT, vtkAnimSegSegmentation::FAITHFUL })
  {
    // Pose 4 fails: in the first pass, and for Default in the later passes too.
    streamer->FailAtPose = 4;
    streamer->Modified();
    vtkNew<vtkAnimSegStreamedSegmentation> segmentation;
    segmentation->SetInputConnection(0, streamer->GetOutputPort());
    segmentation->SetRestPoseConnection(rest->GetOutputPort());
    segmentation->SetMethod(method);
    segmentation->SetNumberOfSegments(6);
    vtkNew<MessageCollector> collector, inputErrors;
    segmentation->AddObserver(vtkCommand::ErrorEvent, collector);
    streamer->AddObserver(vtkCommand::ErrorEvent, inputErrors);
    segmentation->Update(); // returns: the loop over the poses ends at the failure
    EXPECT_NE(collector->Text.find("failed during the loop over the poses"), std::string::npos)
      << collector->Text;
    EXPECT_NE(inputErrors->Text.find("cannot make pose 4"), std::string::npos);
    EXPECT_EQ(segmentation->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(segmentation->GetOutput()->GetPointData()->GetArray("SegmentId"), nullptr);
    // The input repaired, the next update starts over and succeeds.
    streamer->FailAtPose = -1;
    streamer->Modified();
    collector->Text.clear();
    segmentation->Update();
    EXPECT_EQ(collector->Text, "") << "method " << method;
    EXPECT_EQ(segmentation->GetNumberOfPosesDone(), 6);
    EXPECT_NE(segmentation->GetOutput()->GetPointData()->GetArray("SegmentId"), nullptr);
    if (method == vtkAnimSegSegmentation::DEFAULT)
    {
      EXPECT_EQ(segmentation->GetReachedSegments(), 6); // exact for the Default method
    }
  }
}

TEST(StreamedSegmentation, SharedAnimationsEqualTheInMemoryRun)
{
  bool any = false;
  for (const std::string name : { "horse-gallop", "elephant-gallop/elephant-gallop.pvd" })
  {
    const std::string path = SharedAnimation(name);
    if (path.empty())
    {
      continue;
    }
    any = true;
    for (const int method : { vtkAnimSegSegmentation::DEFAULT, vtkAnimSegSegmentation::FAITHFUL })
    {
      Settings settings;
      settings.Method = method;
      // On the horse at 24 the Default result comes from a tree of single vertices (its mesh
      // is small enough for them, animseg::DefaultPresetUsesVertexTrees, and at this count they
      // win), which the streamed run builds from its stored trajectories.
      settings.Segments = name == "horse-gallop" ? 24 : 18;
      const animseg::Labels expected = InMemory(path, settings);
      const animseg::Labels streamed = Streamed(path, settings);
      ASSERT_EQ(streamed.size(), expected.size()) << name;
      EXPECT_TRUE(streamed == expected) << name << ", method " << method;
      if (name == "horse-gallop" && method == vtkAnimSegSegmentation::DEFAULT)
      {
        // Without the trees from single vertices: both agree, on another result.
        settings.VertexTreeMemoryLimit = 0.0;
        const animseg::Labels overSegmentsOnly = InMemory(path, settings);
        EXPECT_TRUE(Streamed(path, settings) == overSegmentsOnly);
        EXPECT_FALSE(overSegmentsOnly == expected);
      }
    }
  }
  if (!any)
  {
    GTEST_SKIP() << "shared data absent (ANIMSEG_SHARED_DATA)";
  }
}

TEST(StreamedSegmentation, RejectsACollapsingTriangleLikeTheInMemoryRun)
{
  TempDir dir("animseg-streamed-");
  WriteBendingGrid(dir / "collapse", false, 3);
  Settings settings;
  settings.Segments = 2;
  const std::string inMemory = InMemoryErrors(dir / "collapse", settings);
  std::string streamed;
  EXPECT_EQ(Streamed(dir / "collapse", settings, &streamed).size(), 0);
  const std::string fault = ZeroAreaFault(inMemory);
  EXPECT_NE(fault.find("pose 3 ('" + (dir / "collapse/04.obj") + "'): triangle "), std::string::npos)
    << inMemory;
  EXPECT_EQ(ZeroAreaFault(streamed), fault) << streamed;
}

TEST(StreamedSegmentation, AcceptsAFarVertexLikeTheInMemoryRun)
{
  TempDir dir("animseg-streamed-");
  WriteBendingGrid(dir / "far", true, -1);
  Settings settings;
  settings.Segments = 2;
  EXPECT_EQ(InMemoryErrors(dir / "far", settings), "");
  EXPECT_GT(InMemory(dir / "far", settings).size(), 0);
  std::string streamed;
  EXPECT_GT(Streamed(dir / "far", settings, &streamed).size(), 0);
  EXPECT_EQ(streamed, "");
}

TEST(StreamedSegmentation, HoldsTheSettingsOfTheInMemoryFilter)
{
  vtkNew<vtkAnimSegSegmentation> inMemory;
  vtkNew<vtkAnimSegStreamedSegmentation> streamed;
  const animseg::MethodSettings a = inMemory->GetSettings(), b = streamed->GetSettings();
  EXPECT_EQ(a.Method, b.Method);
  EXPECT_EQ(a.NumberOfSegments, b.NumberOfSegments);
  EXPECT_EQ(a.H, b.H);
  EXPECT_EQ(streamed->GetH(), inMemory->GetH());
  EXPECT_EQ(a.NumberOfClusters, b.NumberOfClusters);
  EXPECT_EQ(a.NumberOfRefinementIterations, b.NumberOfRefinementIterations);
  EXPECT_EQ(a.VertexTreeMemoryLimit, b.VertexTreeMemoryLimit);
  EXPECT_EQ(a.AlternativeGroupings, b.AlternativeGroupings);
  EXPECT_EQ(streamed->CheckSettings(), "");
  streamed->SetFeatureToStretch();
  streamed->SetMethodToFaithful();
  streamed->SetOverSegmentationModeToVariable();
  const std::string message = streamed->CheckSettings();
  EXPECT_NE(message.find("rotation angle or vector"), std::string::npos) << message;
  EXPECT_NE(message.find("one over-segmentation for all poses"), std::string::npos) << message;
}

TEST(StreamedSegmentation, TheRotationAngleForTheDefaultMethodToo)
{
  TempDir dir("animseg-streamed-");
  WriteSynthetic(dir / "series", 8);
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName((dir / "series").c_str());
  vtkNew<vtkAnimSegSegmentation> inMemory;
  inMemory->SetInputConnection(0, reader->GetOutputPort(0));
  inMemory->SetRestPoseConnection(reader->GetOutputPort(1));
  inMemory->SetFeatureToRotationAngle();
  inMemory->SetNumberOfSegments(7);
  inMemory->Update();
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(inMemory->GetOutputDataObject(0), 0);
  const animseg::Labels expected =
    vtkAnimSegEigen::ToLabels(pose->GetPointData()->GetArray("SegmentId"));
  vtkNew<vtkAnimSegSequenceReader> streamingReader;
  streamingReader->SetFileName((dir / "series").c_str());
  streamingReader->StreamPosesOn();
  vtkNew<vtkAnimSegStreamedSegmentation> streamed;
  streamed->SetInputConnection(0, streamingReader->GetOutputPort(0));
  streamed->SetRestPoseConnection(streamingReader->GetOutputPort(1));
  streamed->SetSettings(inMemory->GetSettings());
  streamed->Update();
  vtkDataArray* array = streamed->GetOutput()->GetPointData()->GetArray("SegmentId");
  ASSERT_NE(array, nullptr);
  EXPECT_TRUE(vtkAnimSegEigen::ToLabels(array) == expected);
  EXPECT_EQ(streamed->GetUsedNumberOfClusters(), inMemory->GetUsedNumberOfClusters());
}
