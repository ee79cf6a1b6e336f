"""Reading, writing and inspecting pose series with plain VTK objects."""

import warnings

from animseg.AnimSegCore import vtkAnimSegPoseSeries, vtkAnimSegPoseSeriesAlgorithm
from animseg.AnimSegIO import vtkAnimSegSequenceReader, vtkAnimSegSeriesWriter
from animseg.errors import require_pose, require_series, run_stage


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
    run_stage(reader, f"reading {path}")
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
    require_series(series)
    require_pose(rest)
    writer = vtkAnimSegSeriesWriter()
    writer.SetInputDataObject(0, series)
    if rest is not None:
        writer.SetInputDataObject(1, rest)
    writer.SetFileName(str(directory))
    run_stage(writer)  # the writer's message names the folder


def validate(series, rest=None, minimum_poses=1):
    """Returns "" for a valid pose series, else the message naming the first fault."""
    return vtkAnimSegPoseSeries.Validate(series, rest, minimum_poses, True)


def number_of_poses(series):
    return vtkAnimSegPoseSeries.GetNumberOfPoses(series)


def poses(series):
    """The poses of a series, in order, as a list of vtkPolyData."""
    return [vtkAnimSegPoseSeries.GetPose(series, i) for i in range(number_of_poses(series))]


def set_number_of_threads(count):
    """Library-wide default thread count of every kernel (0: all cores); counts above
    ``vtkAnimSegPoseSeriesAlgorithm.GetMaximumNumberOfThreads()`` are clamped, with a warning."""
    count = int(count)
    if count < 0:
        raise ValueError(f"the thread count must be 0 (all cores) or positive, got {count}")
    most = vtkAnimSegPoseSeriesAlgorithm.GetMaximumNumberOfThreads()
    if count > most:
        warnings.warn(f"{count} threads is more than the most AnimSeg runs; using {most}",
                      RuntimeWarning, stacklevel=2)
        count = most
    vtkAnimSegPoseSeriesAlgorithm.SetGlobalNumberOfThreads(count)


def get_number_of_threads():
    return vtkAnimSegPoseSeriesAlgorithm.GetGlobalNumberOfThreads()
