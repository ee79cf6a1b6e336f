"""pvbatch test of the AnimSeg ParaView plugin (run by ctest under xvfb-run, see CMakeLists.txt).

Loads the plugin, opens the elephant's .pvd (../shared/data/elephant-gallop, read in place),
runs the documented chain

    PVD reader -> Group Time Steps -> AnimSeg Segmentation (rest pose: rest.vtp)
               -> AnimSeg Color Propagation -> AnimSeg Series To Time Steps

checks the segment count and the array names, changes the segment count and checks again,
checks that the output is a time series whose time changes only pick another pose, and saves a
screenshot that must not be blank. Prints "SKIP: ..." (ctest SKIP_REGULAR_EXPRESSION) when the
shared data or the plugin is absent.

Environment: ANIMSEG_PARAVIEW_PLUGIN (the plugin's .so, or a folder searched for AnimSeg.so),
ANIMSEG_SHARED_DATA, ANIMSEG_TEST_OUTPUT (folder for the screenshot).
"""

import glob
import os
import sys
import time


def skip(message):
    print("SKIP: " + message)
    sys.exit(0)


def check(condition, message):
    if not condition:
        print("FAILED: " + message)
        sys.exit(1)
    print("ok: " + message)


def find_plugin():
    path = os.environ.get("ANIMSEG_PARAVIEW_PLUGIN", "")
    if os.path.isdir(path):
        found = sorted(glob.glob(os.path.join(path, "**", "AnimSeg.so"), recursive=True))
        path = found[0] if found else ""
    return path if os.path.isfile(path) else None


def segment_range(proxy):
    array = proxy.PointData["SegmentId"]
    return tuple(int(v) for v in array.GetRange(0))


def main():
    data = os.environ.get("ANIMSEG_SHARED_DATA", "")
    elephant = os.path.join(data, "elephant-gallop")
    pvd = os.path.join(elephant, "elephant-gallop.pvd")
    rest_file = os.path.join(elephant, "rest.vtp")
    if not (data and os.path.isfile(pvd) and os.path.isfile(rest_file)):
        skip("the shared elephant animation (ANIMSEG_SHARED_DATA/elephant-gallop) is absent")
    plugin = find_plugin()
    if plugin is None:
        skip("the AnimSeg plugin was not found (ANIMSEG_PARAVIEW_PLUGIN=%r)"
             % os.environ.get("ANIMSEG_PARAVIEW_PLUGIN", ""))
    output_dir = os.environ.get("ANIMSEG_TEST_OUTPUT", os.getcwd())

    from paraview import simple as pv
    from paraview import servermanager

    pv.LoadPlugin(plugin, remote=False)  # adds the proxies to paraview.simple
    for name in ("AnimSegSegmentation", "AnimSegColorPropagation", "AnimSegSkinningError",
                 "AnimSegSeriesToTimeSteps", "AnimSegPoseFeature", "AnimSegPoseClustering",
                 "AnimSegOverSegmentation", "AnimSegCleaning", "AnimSegMotionMerge",
                 "AnimSegSyntheticAnimation", "AnimSegSequenceReader"):
        check(hasattr(pv, name), "the plugin provides " + name)

    reader = pv.PVDReader(FileName=pvd)
    check(len(reader.TimestepValues) == 48, "the .pvd is a time series of 48 steps")
    rest = pv.XMLPolyDataReader(FileName=rest_file)
    group = pv.GroupTimeSteps(Input=reader)

    segmentation = pv.AnimSegSegmentation(Input=group, RestPose=rest)
    check(segmentation.NumberOfSegments == 18 and segmentation.Method == "Default",
          "Segmentation defaults: Default method, 18 segments")
    check(segmentation.VertexTreeMemoryLimit == 64,
          "Segmentation default: trees from single vertices within 64 MiB")
    check(segmentation.AlternativeGroupings == 1,
          "Segmentation default: the alternative groupings on")
    segmentation.NumberOfSegments = 12
    start = time.time()
    segmentation.UpdatePipeline()
    print("segmentation of 48 poses: %.2f s" % (time.time() - start))
    info = segmentation.GetDataInformation()
    check(info.GetNumberOfPoints() == 48 * 42321, "48 poses of 42321 points in the output")
    names = set(segmentation.PointData.keys())
    check({"SegmentId", "PoseClusterId"} <= names, "arrays SegmentId, PoseClusterId: %s" % sorted(names))
    check(segment_range(segmentation) == (0, 11), "SegmentId 0..11: %s" % (segment_range(segmentation),))
    segmentation.UpdatePropertyInformation()
    check(segmentation.GetPropertyValue("ReachedSegments") == 12, "ReachedSegments 12")

    colors = pv.AnimSegColorPropagation(Input=segmentation)
    colors.UpdatePipeline()
    color_array = colors.PointData["SegmentColor"]
    check(color_array is not None and color_array.GetNumberOfComponents() == 3,
          "SegmentColor with 3 components")
    check("SegmentColorIndex" in colors.PointData.keys(), "SegmentColorIndex")

    series = pv.AnimSegSeriesToTimeSteps(Input=colors)
    series.UpdatePipelineInformation()
    times = list(series.TimestepValues)
    check(times == [float(i) for i in range(48)], "the output is a time series of 48 steps")
    series.UpdatePipeline(0.0)
    check({"SegmentId", "SegmentColor"} <= set(series.PointData.keys()),
          "each step carries SegmentId and SegmentColor")
    check(series.GetDataInformation().GetNumberOfPoints() == 42321, "one pose per step")
    bounds0 = series.GetDataInformation().GetBounds()
    segmentation.UpdatePropertyInformation()
    runs = segmentation.GetPropertyValue("ExecutionCount")
    series.UpdatePipeline(24.0)
    bounds24 = series.GetDataInformation().GetBounds()
    check(bounds0 != bounds24, "time 24 shows another pose than time 0")
    series.UpdatePropertyInformation()
    check(series.GetPropertyValue("PoseIndex") == 24, "time 24 is pose 24")
    segmentation.UpdatePropertyInformation()
    check(segmentation.GetPropertyValue("ExecutionCount") == runs,
          "changing the time does not re-run the segmentation (%d runs)" % runs)

    segmentation.NumberOfSegments = 6
    start = time.time()
    series.UpdatePipeline(24.0)
    print("re-target 12 -> 6 segments: %.2f s" % (time.time() - start))
    check(segment_range(series) == (0, 5), "after NumberOfSegments = 6: SegmentId 0..5: %s"
          % (segment_range(series),))
    segmentation.UpdatePropertyInformation()
    check(segmentation.GetPropertyValue("ReachedSegments") == 6, "ReachedSegments 6")

    error = pv.AnimSegSkinningError(Input=segmentation, RestPose=rest)
    error.UpdatePipeline()
    check("SkinningError" in error.PointData.keys(), "Skinning Error gives SkinningError")

    # AnimSeg's own reader gives the series and its rest pose without Group Time Steps.
    animation = pv.AnimSegSequenceReader(FileName=pvd)
    animation.UpdatePipeline()
    check(animation.GetDataInformation().GetNumberOfPoints() == 48 * 42321,
          "AnimSeg Sequence Reader: 48 poses")
    direct = pv.AnimSegSegmentation(Input=pv.OutputPort(animation, 0),
                                    RestPose=pv.OutputPort(animation, 1), NumberOfSegments=6)
    direct.UpdatePipeline()
    check(segment_range(direct) == (0, 5), "the reader's series segments too: SegmentId 0..5")

    # The screenshot: pose 24 coloured by the segment colours (RGB, no lookup table).
    view = pv.CreateView("RenderView")
    view.ViewSize = [640, 400]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.ViewTime = 24.0
    display = pv.Show(series, view)
    pv.ColorBy(display, ("POINTS", "SegmentColor"))
    display.MapScalars = 0
    pv.Render(view)  # the first render resets the camera: place it afterwards
    view.CameraPosition = [-2.0, 1.2, 2.6]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.ResetCamera()
    view.GetActiveCamera().Dolly(1.6)
    pv.Render(view)
    screenshot = os.path.join(output_dir, "ParaViewPluginElephant.png")
    pv.SaveScreenshot(screenshot, view, ImageResolution=[640, 400])
    check(os.path.isfile(screenshot), "screenshot " + screenshot)

    from vtkmodules.vtkIOImage import vtkPNGReader
    png = vtkPNGReader()
    png.SetFileName(screenshot)
    png.Update()
    image = png.GetOutput()
    scalars = image.GetPointData().GetScalars()
    pixels = image.GetNumberOfPoints()
    ncomp = scalars.GetNumberOfComponents()
    colours = set()
    foreground = 0
    for i in range(0, pixels, 7):
        rgb = tuple(int(scalars.GetComponent(i, c)) for c in range(3))
        colours.add(rgb)
        if rgb != (255, 255, 255):
            foreground += 1
    fraction = foreground / float(len(range(0, pixels, 7)))
    print("screenshot: %d components, %.1f%% non-background pixels, %d colours"
          % (ncomp, 100 * fraction, len(colours)))
    check(fraction > 0.05, "the screenshot is not blank")
    check(len(colours) > 6, "the screenshot shows several segment colours")
    print("PASSED")


main()
