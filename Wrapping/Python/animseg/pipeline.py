"""The whole method in one call, in memory or reading one pose at a time.

The keyword arguments are the settings of ``vtkAnimSegMethodAlgorithm`` (the kernel's
``animseg::MethodSettings``): ``None`` leaves a setting at its default, words are those of the
command line (``method="faithful"``, ``mode="variable"``, ...). The filter checks them all at
once; a fault raises ``ValueError`` with its message.
"""

from animseg.AnimSegIO import vtkAnimSegSequenceReader
from animseg.AnimSegSegmentation import (
    vtkAnimSegColorPropagation,
    vtkAnimSegMethodAlgorithm,
    vtkAnimSegSegmentation,
    vtkAnimSegStreamedSegmentation,
)
from animseg.errors import require_pose, require_series, run_stage


def _choice(key, word):
    """The enum value of ``word`` in the kernel's word table of ``key``."""
    error = vtkAnimSegMethodAlgorithm.GetChoiceError(key, str(word))
    if error:
        raise ValueError(error)
    return vtkAnimSegMethodAlgorithm.GetChoiceValue(key, str(word))


def configure(seg, method=None, segments=None, clusters=None, h=None, mode=None, feature=None,
              clustering=None, pose_stage=None, refine_iterations=None, vertex_tree_limit=None,
              alternative_groupings=None):
    """Sets the given settings of a ``vtkAnimSegMethodAlgorithm`` (``None``: left as it is) and
    raises ``ValueError`` with the filter's check (``CheckSettings``) when they are out of range
    or contradict each other. ``h`` cleans with h instead of a count (``NumberOfSegments`` 0)."""
    if h is not None and segments is not None:
        raise ValueError("give either h or segments, not both")
    words = {"method": (method, seg.SetMethod), "mode": (mode, seg.SetOverSegmentationMode),
             "feature": (feature, seg.SetFeature),
             "clustering": (clustering, seg.SetClusteringMethod)}
    for key, (word, setter) in words.items():
        if word is not None:
            setter(_choice(key, word))
    numbers = [(segments, seg.SetNumberOfSegments, int), (clusters, seg.SetNumberOfClusters, int),
               (h, seg.SetH, float), (pose_stage, seg.SetUsePoseStage, bool),
               (refine_iterations, seg.SetNumberOfRefinementIterations, int),
               (vertex_tree_limit, seg.SetVertexTreeMemoryLimit, float),
               (alternative_groupings, seg.SetAlternativeGroupings, bool)]
    for value, setter, kind in numbers:
        if value is not None:
            setter(kind(value))
    if h is not None:
        seg.SetNumberOfSegments(0)
    error = seg.CheckSettings()
    if error:
        raise ValueError(error)
    return seg


def segment(series, rest=None, method=None, segments=None, clusters=None, h=None, mode=None,
            feature=None, clustering=None, pose_stage=None, refine_iterations=None, colors=True,
            vertex_tree_limit=None, alternative_groupings=None):
    """Segments an animation and returns a new series with ``SegmentId`` (and ``SegmentColor``).

    ``method="default"`` (the default: per-pose clusters -> over-segmentation -> motion merge ->
    boundary refinement) always reaches ``segments`` (default 18) exactly; ``method="faithful"``
    is the paper's method (angle feature, top-down clusters, p2p-cleaning) with ``h`` or the
    ``segments`` count nearest reachable. ``rest`` is the rest pose (default: the first pose). The
    input is not modified. The settings (see ``configure``) are the properties of
    ``vtkAnimSegSegmentation``: ``clusters`` NumberOfClusters, ``mode`` OverSegmentationMode,
    ``pose_stage`` UsePoseStage, ``refine_iterations`` NumberOfRefinementIterations,
    ``vertex_tree_limit`` VertexTreeMemoryLimit (MiB; 0: no merge trees from single vertices,
    faster on small meshes), ``alternative_groupings`` AlternativeGroupings (False: without the
    regrouped last merge and the spectral grouping, a little faster at fine counts).
    """
    seg = configure(vtkAnimSegSegmentation(), method=method, segments=segments,
                    clusters=clusters, h=h, mode=mode, feature=feature, clustering=clustering,
                    pose_stage=pose_stage, refine_iterations=refine_iterations,
                    vertex_tree_limit=vertex_tree_limit,
                    alternative_groupings=alternative_groupings)
    require_series(series)
    require_pose(rest)
    seg.SetInputDataObject(0, series)
    if rest is not None:
        seg.SetRestPoseData(rest)
    last = seg
    if colors:
        painter = vtkAnimSegColorPropagation()
        painter.SetInputConnection(seg.GetOutputPort())
        last = painter
    run_stage(last, "segmentation")
    return last.GetOutputDataObject(0)


def segment_streamed(path, rest=None, method=None, segments=None, clusters=None, h=None,
                     clustering=None, refine_iterations=None, controller=None,
                     vertex_tree_limit=None, alternative_groupings=None):
    """Segments the animation at ``path`` (a folder of frames or a .pvd) reading one pose at a
    time, and returns the rest pose (``vtkPolyData``) with ``SegmentId``.

    The result equals ``segment`` on the whole series with the same settings. The faithful
    method keeps 4 bytes per vertex per pose (cluster labels); the default method reads the poses
    four times (per-pose stages, a pass of fit statistics per merge cost, trajectories; three
    without refinement) and keeps each
    pose's points for its refinement (12 bytes per vertex per pose for float32 files). ``rest``
    names a rest-pose file (default: the ``rest.<ext>`` file beside the frames, else the first
    frame). Under mpirun the poses are shared among the processes of ``controller`` (default:
    VTK's global controller, see ``animseg.mpi_controller``); every process returns the same
    result. The settings are as in ``segment``.
    """
    seg = configure(vtkAnimSegStreamedSegmentation(), method=method, segments=segments,
                    clusters=clusters, h=h, clustering=clustering,
                    refine_iterations=refine_iterations, vertex_tree_limit=vertex_tree_limit,
                    alternative_groupings=alternative_groupings)
    if controller is not None:
        seg.SetController(controller)
    reader = vtkAnimSegSequenceReader()
    reader.SetFileName(str(path))
    if rest is not None:
        reader.SetRestPoseFileName(str(rest))
    reader.StreamPosesOn()
    run_stage(reader, f"reading {path}")  # the first pose and the rest pose only
    seg.SetInputConnection(0, reader.GetOutputPort(0))
    seg.SetRestPoseConnection(reader.GetOutputPort(1))
    run_stage(seg, "streamed segmentation")
    return seg.GetOutputDataObject(0)
