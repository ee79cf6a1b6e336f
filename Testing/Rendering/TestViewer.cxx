#include "vtkAnimSegMotionMerge.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSyntheticAnimationSource.h"
#include "vtkAnimSegViewer.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkSliderRepresentation.h"
#include "vtkSliderWidget.h"

#include "vtkAnimSegPoseSeries.h"

#include <gtest/gtest.h>

#include "RenderingTestUtilities.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>

namespace
{
using animseg_test::DifferentPixels;
using animseg_test::OutputDirectory;

vtkSmartPointer<vtkImageData> Copy(vtkImageData* image)
{
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(image);
  return copy;
}

} // namespace

class ViewerTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->Source->SetResolution(8);
    this->Source->SetNumberOfPoses(8);
    this->Merge->SetInputConnection(this->Source->GetOutputPort(0));
    this->Merge->SetRestPoseConnection(this->Source->GetOutputPort(1));
    this->Merge->StartFromVerticesOn();
    this->Merge->SetNumberOfSegments(10);
    this->Viewer->SetInputConnection(this->Merge->GetOutputPort());
    this->Viewer->SetResolutionAlgorithm(this->Merge);
    this->Viewer->SetResolutionParameterToNumberOfSegments();
    this->Viewer->SetResolutionRange(2, 30);
    this->Viewer->SetResolution(10);
    this->Viewer->SetViewDirection(0, 0, -1);
    this->Viewer->SetWindowSize(500, 400);
    this->Viewer->OffScreenOn();
  }
  vtkNew<vtkAnimSegSyntheticAnimationSource> Source;
  vtkNew<vtkAnimSegMotionMerge> Merge;
  vtkNew<vtkAnimSegViewer> Viewer;
};

TEST_F(ViewerTest, SlidersChangeTheImage)
{
  ASSERT_EQ(this->Viewer->Initialize(), 1);
  EXPECT_EQ(this->Viewer->GetNumberOfPoses(), 8);
  EXPECT_EQ(this->Viewer->GetNumberOfSegments(), 10);
  EXPECT_NE(std::string(this->Viewer->GetStatusText()).find("segments: 10"), std::string::npos)
    << this->Viewer->GetStatusText();
  auto first = Copy(this->Viewer->GetImage());
  int dims[3];
  first->GetDimensions(dims);
  EXPECT_EQ(dims[0], 500);
  EXPECT_EQ(dims[1], 400);

  this->Viewer->SetPose(5);
  EXPECT_EQ(this->Viewer->GetPose(), 5);
  EXPECT_NE(std::string(this->Viewer->GetStatusText()).find("pose 5"), std::string::npos);
  auto posed = Copy(this->Viewer->GetImage());
  EXPECT_GT(DifferentPixels(first, posed), 100) << "another pose, another image";
  std::printf("pose change: %.2f ms\n", 1000 * this->Viewer->GetLastChangeSeconds());

  const int builds = this->Merge->GetTreeBuildCount();
  ASSERT_EQ(this->Viewer->SetResolution(20), 1);
  EXPECT_EQ(this->Viewer->GetNumberOfSegments(), 20);
  EXPECT_EQ(this->Merge->GetNumberOfSegments(), 20);
  EXPECT_EQ(this->Merge->GetTreeBuildCount(), builds) << "re-targeted, not rebuilt";
  EXPECT_NE(std::string(this->Viewer->GetStatusText()).find("segments: 20"), std::string::npos);
  auto finer = Copy(this->Viewer->GetImage());
  EXPECT_GT(DifferentPixels(posed, finer), 100) << "another resolution, another image";
  std::printf("resolution change: %.2f ms\n", 1000 * this->Viewer->GetLastChangeSeconds());

  EXPECT_TRUE(this->Viewer->HandleKey("Up"));
  EXPECT_EQ(this->Viewer->GetResolution(), 21);
  EXPECT_EQ(this->Viewer->GetNumberOfSegments(), 21);
  EXPECT_TRUE(this->Viewer->HandleKey("Down"));
  EXPECT_TRUE(this->Viewer->HandleKey("Down"));
  EXPECT_EQ(this->Viewer->GetNumberOfSegments(), 19);
  this->Viewer->SetResolution(1000);
  EXPECT_EQ(this->Viewer->GetResolution(), 30) << "clamped to the range";
  EXPECT_TRUE(this->Viewer->HandleKey("Right"));
  EXPECT_EQ(this->Viewer->GetPose(), 6);
  EXPECT_TRUE(this->Viewer->HandleKey("Left"));
  EXPECT_EQ(this->Viewer->GetPose(), 5);
  EXPECT_FALSE(this->Viewer->HandleKey("x"));
}

TEST_F(ViewerTest, MovingTheSliderWidgetsChangesPoseAndResolution)
{
  ASSERT_EQ(this->Viewer->Initialize(), 1);
  vtkSliderWidget* pose = this->Viewer->GetPoseSlider();
  vtkSliderWidget* resolution = this->Viewer->GetResolutionSlider();
  ASSERT_NE(pose, nullptr);
  ASSERT_NE(resolution, nullptr);
  auto before = Copy(this->Viewer->GetImage());
  // What a drag does: the representation's value changes and the widget fires its events.
  static_cast<vtkSliderRepresentation*>(pose->GetRepresentation())->SetValue(3.4);
  pose->InvokeEvent(vtkCommand::InteractionEvent);
  EXPECT_EQ(this->Viewer->GetPose(), 3) << "rounded to a pose";
  static_cast<vtkSliderRepresentation*>(resolution->GetRepresentation())->SetValue(14.6);
  resolution->InvokeEvent(vtkCommand::InteractionEvent);
  EXPECT_EQ(this->Viewer->GetResolution(), 15) << "applied while dragging, rounded to a count";
  EXPECT_EQ(this->Viewer->GetNumberOfSegments(), 15);
  EXPECT_FALSE(this->Viewer->GetShowingPreview()) << "a motion merge has no preview";
  const int executions = this->Merge->GetExecutionCount();
  resolution->InvokeEvent(vtkCommand::EndInteractionEvent);
  EXPECT_EQ(this->Viewer->GetResolution(), 15);
  EXPECT_EQ(this->Merge->GetExecutionCount(), executions) << "nothing left to do on release";
  EXPECT_GT(DifferentPixels(before, this->Viewer->GetImage()), 100);
}

TEST(Viewer, DraggingTheDefaultPipelinePreviewsAndReleasingRefines)
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->SetResolution(8);
  source->SetNumberOfPoses(6);
  vtkNew<vtkAnimSegSegmentation> segmentation;
  segmentation->SetInputConnection(source->GetOutputPort(0));
  segmentation->SetRestPoseConnection(source->GetOutputPort(1));
  segmentation->SetNumberOfClusters(8);
  segmentation->SetNumberOfSegments(4);
  vtkNew<vtkAnimSegViewer> viewer;
  viewer->SetInputConnection(segmentation->GetOutputPort());
  viewer->SetResolutionAlgorithm(segmentation);
  viewer->SetResolutionParameterToNumberOfSegments();
  viewer->SetResolutionRange(2, 12);
  viewer->SetResolution(4);
  viewer->OffScreenOn();
  viewer->SetWindowSize(300, 300);
  ASSERT_EQ(viewer->Initialize(), 1);
  vtkSliderWidget* slider = viewer->GetResolutionSlider();
  ASSERT_NE(slider, nullptr);
  auto* representation = static_cast<vtkSliderRepresentation*>(slider->GetRepresentation());

  representation->SetValue(7);
  slider->InvokeEvent(vtkCommand::InteractionEvent);
  EXPECT_TRUE(viewer->GetShowingPreview());
  EXPECT_TRUE(segmentation->GetPreview());
  EXPECT_EQ(viewer->GetNumberOfSegments(), 7) << "the preview has the count already";
  EXPECT_NE(std::string(viewer->GetStatusText()).find("preview"), std::string::npos);

  slider->InvokeEvent(vtkCommand::EndInteractionEvent);
  EXPECT_FALSE(viewer->GetShowingPreview());
  EXPECT_FALSE(segmentation->GetPreview());
  EXPECT_EQ(viewer->GetNumberOfSegments(), 7);
  EXPECT_EQ(std::string(viewer->GetStatusText()).find("preview"), std::string::npos);

  // The released result is the pipeline's own refined result at that count.
  vtkNew<vtkAnimSegSegmentation> reference;
  reference->SetInputConnection(source->GetOutputPort(0));
  reference->SetRestPoseConnection(source->GetOutputPort(1));
  reference->SetNumberOfClusters(8);
  reference->SetNumberOfSegments(7);
  reference->Update();
  vtkDataArray* expected = vtkAnimSegPoseSeries::GetPose(reference->GetOutputDataObject(0), 0)
                             ->GetPointData()
                             ->GetArray("SegmentId");
  vtkDataArray* shown = vtkAnimSegPoseSeries::GetPose(segmentation->GetOutputDataObject(0), 0)
                          ->GetPointData()
                          ->GetArray("SegmentId");
  ASSERT_NE(expected, nullptr);
  ASSERT_NE(shown, nullptr);
  ASSERT_EQ(expected->GetNumberOfTuples(), shown->GetNumberOfTuples());
  for (vtkIdType i = 0; i < expected->GetNumberOfTuples(); ++i)
  {
    ASSERT_EQ(expected->GetTuple1(i), shown->GetTuple1(i)) << "point " << i;
  }
}

TEST_F(ViewerTest, ColoursPersistAcrossResolutions)
{
  ASSERT_EQ(this->Viewer->Initialize(), 1);
  // 10 -> 11 segments with the viewer's reference colouring changes few pixels (one segment
  // splits, the rest keep their colours); the same segmentation coloured afresh by a new viewer
  // changes at least as many.
  this->Viewer->SetPose(0);
  auto at10 = Copy(this->Viewer->GetImage());
  this->Viewer->SetResolution(11);
  auto at11 = Copy(this->Viewer->GetImage());
  const long coherent = DifferentPixels(at10, at11);
  EXPECT_GT(coherent, 0) << "one more segment shows";
  // Colour afresh: a viewer without reference colouring (a new viewer on the same pipeline).
  vtkNew<vtkAnimSegViewer> fresh;
  fresh->SetInputConnection(this->Merge->GetOutputPort());
  fresh->SetViewDirection(0, 0, -1);
  fresh->SetWindowSize(500, 400);
  fresh->OffScreenOn();
  this->Merge->SetNumberOfSegments(11);
  ASSERT_EQ(fresh->Initialize(), 1);
  auto fresh11 = Copy(fresh->GetImage());
  std::printf("pixels changed 10 -> 11 segments: %ld with propagation, %ld coloured afresh\n",
    coherent, DifferentPixels(at10, fresh11));
  EXPECT_LE(coherent, DifferentPixels(at10, fresh11));
}

TEST_F(ViewerTest, KeysHelpPlayAndScreenshot)
{
  ASSERT_EQ(this->Viewer->Initialize(), 1);
  auto before = Copy(this->Viewer->GetImage());
  EXPECT_TRUE(this->Viewer->HandleKey("h"));
  EXPECT_TRUE(this->Viewer->GetHelpVisible());
  auto help = Copy(this->Viewer->GetImage());
  EXPECT_GT(DifferentPixels(before, help), 200) << "the help text shows";
  this->Viewer->SaveScreenshot((OutputDirectory() + "/TestViewer-help.png").c_str());
  EXPECT_TRUE(this->Viewer->HandleKey("question"));
  EXPECT_FALSE(this->Viewer->GetHelpVisible());

  EXPECT_TRUE(this->Viewer->HandleKey("space"));
  EXPECT_TRUE(this->Viewer->GetPlaying());
  EXPECT_NE(std::string(this->Viewer->GetStatusText()).find("playing"), std::string::npos);
  EXPECT_TRUE(this->Viewer->HandleKey("space"));
  EXPECT_FALSE(this->Viewer->GetPlaying());
  this->Viewer->SetPose(7);
  this->Viewer->NextPose();
  EXPECT_EQ(this->Viewer->GetPose(), 0) << "playing wraps around";

  const std::string prefix = OutputDirectory() + "/TestViewer-";
  this->Viewer->SetScreenshotPrefix(prefix.c_str());
  const std::string file = prefix + "000.png";
  std::remove(file.c_str());
  EXPECT_TRUE(this->Viewer->HandleKey("s"));
  struct stat info;
  EXPECT_EQ(stat(file.c_str(), &info), 0) << file;
  EXPECT_NE(std::string(this->Viewer->GetStatusText()).find("saved"), std::string::npos);
}

TEST(Viewer, AnyUpstreamThroughTheResolutionEvent)
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->SetResolution(8);
  source->SetNumberOfPoses(3);
  source->Update();
  // Show the ground-truth parts as the segmentation (no resolution algorithm): the slider only
  // fires the event.
  vtkNew<vtkAnimSegViewer> viewer;
  viewer->SetInputData(source->GetOutputDataObject(0));
  viewer->SetSegmentArrayName("TruePartId");
  viewer->SetResolutionRange(0, 1);
  viewer->SetResolutionParameterToH();
  viewer->OffScreenOn();
  viewer->SetWindowSize(300, 300);
  struct Seen
  {
    int Calls = 0;
    double Value = -1;
  } seen;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&seen);
  observer->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
    auto* s = static_cast<Seen*>(clientData);
    ++s->Calls;
    s->Value = *static_cast<double*>(callData);
  });
  viewer->AddObserver(vtkAnimSegViewer::ResolutionChangedEvent, observer);
  ASSERT_EQ(viewer->Initialize(), 1);
  EXPECT_EQ(viewer->GetNumberOfSegments(), source->GetNumberOfParts());
  viewer->SetResolution(0.25);
  EXPECT_EQ(seen.Calls, 1);
  EXPECT_DOUBLE_EQ(seen.Value, 0.25);
  EXPECT_NE(std::string(viewer->GetStatusText()).find("h = 0.25"), std::string::npos)
    << viewer->GetStatusText();
}

TEST(Viewer, MissingInputIsAnError)
{
  vtkNew<vtkAnimSegViewer> viewer;
  viewer->OffScreenOn();
  viewer->GlobalWarningDisplayOff();
  EXPECT_EQ(viewer->Initialize(), 0);
  EXPECT_EQ(viewer->GetImage(), nullptr);
  viewer->GlobalWarningDisplayOn();
}
