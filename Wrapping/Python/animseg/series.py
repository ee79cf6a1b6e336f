"""Reading, writing and inspecting pose series with plain VTK objects."""

import re

from animseg.AnimSegCore import vtkAnimSegPoseSeries, vtkAnimSegPoseSeriesAlgorithm
from animseg.AnimSegIO import vtkAnimSegSequenceReader, vtkAnimSegSeriesWriter


class AnimSegError(RuntimeError):
    """A stage failed; the message is the stage's own error."""


def _one_line(text):
    """VTK's error text without its "ERROR: In file, line N" line and "vtkClass (0x..): " prefix."""
    lines = [line for line in str(text).splitlines() if line.strip()]
    if lines and lines[0].startswith("ERROR: In "):
        lines = lines[1:]
    message = " ".join(lines).strip()
    return re.sub(r"^\w+ \(0x[0-9a-fA-F]+\): ", "", message) or "failed"


def _update(algorithm, what=None):
    """Runs `algorithm` (Write() for a writer, else Update()), raising AnimSegError with its own
    one-line error message, after "what: " when `what` is given, when it fails."""
    messages = []

    def on_error(caller, event, calldata=None):
        messages.append(_one_line(calldata) if calldata is not None else "failed")

    def on_executive_error(caller, event, calldata=None):
        pass  # "returned failure for request" repeats the algorithm's own error

    on_error.CallDataType = "string0"
    on_executive_error.CallDataType = "string0"
    executive = algorithm.GetExecutive()
    tag = algorithm.AddObserver("ErrorEvent", on_error)
    executive_tag = executive.AddObserver("ErrorEvent", on_executive_error)
    try:
        ok = algorithm.Write() if algorithm.IsA("vtkWriter") else algorithm.Update()
    finally:
        algorithm.RemoveObserver(tag)
        executive.RemoveObserver(executive_tag)
    if messages or ok == 0:
        message = messages[0] if messages else "failed"
        raise AnimSegError(f"{what}: {message}" if what else message)


def read(path, rest=None, with_rest=False, first=0, last=-1, stride=1):
    """Reads an animation: a folder of frames (.obj, .ply, .stl, .vtp, .vtk) or a .pvd file.

    A file named ``rest.<ext>`` beside the frames is the rest pose (not a frame); ``rest`` gives
    another rest-pose file. Returns the frames as a ``vtkMultiBlockDataSet``, or
    ``(frames, rest_pose)`` when ``with_rest`` is true.
    """
    reader = vtkAnimSegSequenceReader()
    reader.SetFileName(str(path))
    if rest is not None:
        reader.SetRestPoseFileName(str(rest))
    reader.SetFirstFrame(first)
    reader.SetLastFrame(last)
    reader.SetStride(stride)
    _update(reader, f"reading {path}")
    frames = reader.GetOutputDataObject(0)
    if with_rest:
        return frames, reader.GetOutputDataObject(1)
    return frames


def write(series, directory, rest=None):
    """Writes `series` atomically as ``directory/series.pvd`` plus one .vtp per pose and the
    manifest ``directory/.animseg-manifest`` (vtkAnimSegSeriesWriter). An existing ``directory``
    is replaced only when it is empty or AnimSeg wrote it (its manifest lists everything in it),
    and never when it is, lies in or contains a file or folder the poses were read from; else
    AnimSegError is raised with the writer's one-line message and nothing is touched."""
    writer = vtkAnimSegSeriesWriter()
    writer.SetInputDataObject(0, series)
    if rest is not None:
        writer.SetInputDataObject(1, rest)
    writer.SetFileName(str(directory))
    _update(writer)


def validate(series, rest=None, minimum_poses=1):
    """Returns "" for a valid pose series, else the message naming the first fault."""
    return vtkAnimSegPoseSeries.Validate(series, rest, minimum_poses, True)


def number_of_poses(series):
    return vtkAnimSegPoseSeries.GetNumberOfPoses(series)


def poses(series):
    """The poses of a series, in order, as a list of vtkPolyData."""
    return [vtkAnimSegPoseSeries.GetPose(series, i) for i in range(number_of_poses(series))]


def set_number_of_threads(count):
    """Library-wide default thread count of every kernel (0: all cores)."""
    vtkAnimSegPoseSeriesAlgorithm.SetGlobalNumberOfThreads(count)


def get_number_of_threads():
    return vtkAnimSegPoseSeriesAlgorithm.GetGlobalNumberOfThreads()
