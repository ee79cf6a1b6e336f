"""The whole pipeline in one call, with the product's two presets."""

from animseg.AnimSegIO import vtkAnimSegSequenceReader
from animseg.AnimSegSegmentation import (
    vtkAnimSegColorPropagation,
    vtkAnimSegSegmentation,
    vtkAnimSegStreamedSegmentation,
)
from animseg.errors import require_pose, require_series, run_stage

_MODES = {"offline": 0, "realtime": 1, "variable": 2}
_CLUSTERINGS = {"topdown": 0, "region": 1}
_FEATURES = {
    "auto": vtkAnimSegSegmentation.FEATURE_BY_METHOD,
    "angle": vtkAnimSegSegmentation.ROTATION_ANGLE,
    "vector": vtkAnimSegSegmentation.ROTATION_VECTOR,
    "stretch": vtkAnimSegSegmentation.STRETCH,
    "displacement": vtkAnimSegSegmentation.DISPLACEMENT,
}


def _choice(name, value, table):
    if value not in table:
        raise ValueError(f"{name} must be one of {', '.join(table)}, got {value!r}")
    return table[value]


def _configure(seg, method, segments, clusters, h, clustering, refine_iterations,
               vertex_tree_limit, alternative_groupings):
    """The settings both segmentation filters share, checked."""
    if method not in ("default", "faithful"):
        raise ValueError(f"method must be 'default' or 'faithful', got {method!r}")
    if method == "faithful":
        seg.SetMethodToFaithful()
    else:
        seg.SetMethodToDefault()
        if h is not None:
            raise ValueError("h is a parameter of the faithful method")
    seg.SetNumberOfClusters(int(clusters))
    if h is not None:
        if not 0.0 <= h <= 1.0:
            raise ValueError(f"h must be in [0, 1], got {h}")
        seg.SetH(float(h))
        seg.SetNumberOfSegments(0)
    else:
        seg.SetNumberOfSegments(int(segments))
    seg.SetClusteringMethod(_choice("clustering", clustering, _CLUSTERINGS))
    seg.SetNumberOfRefinementIterations(int(refine_iterations))
    if vertex_tree_limit is not None:
        if not vertex_tree_limit >= 0:
            raise ValueError(f"vertex_tree_limit must be 0 or more MiB, got {vertex_tree_limit}")
        seg.SetVertexTreeMemoryLimit(float(vertex_tree_limit))
    seg.SetAlternativeGroupings(bool(alternative_groupings))


def segment(series, rest=None, method="default", segments=18, clusters=0, h=None,
            mode="offline", feature="auto", clustering="topdown", pose_stage=True,
            refine_iterations=10, colors=True, vertex_tree_limit=None,
            alternative_groupings=True):
    """Segments an animation and returns a new series with ``SegmentId`` (and ``SegmentColor``).

    ``method="default"`` (per-pose clusters -> over-segmentation -> motion merge -> boundary
    refinement) always reaches ``segments`` exactly; ``method="faithful"`` is the paper's method
    (angle feature, top-down clusters, p2p-cleaning) with ``h`` or the ``segments`` count nearest
    reachable. ``rest`` is the rest pose (default: the first pose). The input is not modified.
    ``vertex_tree_limit`` (MiB) bounds the default method's merge trees from single vertices
    (``VertexTreeMemoryLimit``; None: the preset's 64, about 13k vertices at 48 poses; 0: never,
    faster on small meshes). ``alternative_groupings=False`` skips the default method's
    regrouped last merge and spectral grouping and runs its multi-level cuts for every merge
    tree (``AlternativeGroupings``): never better, a little faster at fine counts.
    """
    seg = vtkAnimSegSegmentation()
    _configure(seg, method, segments, clusters, h, clustering, refine_iterations,
               vertex_tree_limit, alternative_groupings)
    require_series(series)
    require_pose(rest)
    seg.SetOverSegmentationMode(_choice("mode", mode, _MODES))
    seg.SetFeature(_choice("feature", feature, _FEATURES))
    seg.SetUsePoseStage(bool(pose_stage))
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


def segment_streamed(path, rest=None, method="default", segments=18, clusters=0, h=None,
                     clustering="topdown", refine_iterations=10, controller=None,
                     vertex_tree_limit=None, alternative_groupings=True):
    """Segments the animation at ``path`` (a folder of frames or a .pvd) reading one pose at a
    time, and returns the rest pose (``vtkPolyData``) with ``SegmentId``.

    The result equals ``segment`` on the whole series with the same settings. The faithful
    method keeps 4 bytes per vertex per pose (cluster labels); the default method reads the poses
    four times (per-pose stages, two passes of fit statistics, trajectories) and keeps each
    pose's points for its refinement (12 bytes per vertex per pose for float32 files). ``rest``
    names a rest-pose file (default: the ``rest.<ext>`` file beside the frames, else the first
    frame). Under mpirun the poses are
    shared among the processes of ``controller`` (default: VTK's global controller, see
    ``animseg.mpi_controller``); every process returns the same result. ``vertex_tree_limit``
    and ``alternative_groupings`` are as in ``segment``.
    """
    seg = vtkAnimSegStreamedSegmentation()
    _configure(seg, method, segments, clusters, h, clustering, refine_iterations,
               vertex_tree_limit, alternative_groupings)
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
