"""The interactive viewer from Python."""

from animseg.AnimSegRendering import vtkAnimSegViewer
from animseg.AnimSegSegmentation import vtkAnimSegSegmentation
from animseg.errors import require_pose, require_series, run_stage
from animseg.pipeline import configure


def view(series, rest=None, segments=None, method=None, clusters=None, max_segments=60,
         screenshot=None):
    """Opens a render window on `series` segmented with `method`: a pose slider, a segment-count
    slider (only the last stages re-run), the count on screen, keys listed on 'h' or '?'.

    The settings are as in ``animseg.segment`` (``None``: the default). With
    ``screenshot="file.png"`` it renders once off-screen, saves the file and returns the viewer
    instead of entering the event loop (for scripts and tests).
    """
    require_series(series)
    require_pose(rest)
    segmentation = configure(vtkAnimSegSegmentation(), method=method, segments=segments,
                             clusters=clusters)
    segmentation.SetInputDataObject(0, series)
    if rest is not None:
        segmentation.SetRestPoseData(rest)
    run_stage(segmentation, "segmentation")

    viewer = vtkAnimSegViewer()
    viewer.SetInputConnection(segmentation.GetOutputPort())
    viewer.SetResolutionAlgorithm(segmentation)
    viewer.SetResolutionParameterToNumberOfSegments()
    viewer.SetResolutionRange(1, max(2, int(max_segments)))
    viewer.SetResolutionStep(1)
    viewer.SetOffScreen(screenshot is not None)
    if not viewer.Initialize():
        raise RuntimeError("the viewer could not start (is an X display available?)")
    viewer.SetResolution(segmentation.GetNumberOfSegments())
    if screenshot is not None:
        if not viewer.SaveScreenshot(str(screenshot)):
            raise RuntimeError(f"cannot write {screenshot}")
        return viewer
    viewer.Start()
    return viewer
