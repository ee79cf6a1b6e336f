"""A skinning rig from an animation, written as glTF 2.0 binary (.glb)."""

from animseg.AnimSegIOGLTF import vtkAnimSegGLTFRigWriter
from animseg.AnimSegSegmentation import vtkAnimSegRigFit, vtkAnimSegSegmentation
from animseg.errors import require_pose, require_series, run_stage


def rig(series, bones, output=None, rest=None, influences=4, iterations=5, root=-1, fps=0.0,
        segment_id=None, refine_iterations=0):
    """Fits a rig with one rigid bone per segment and returns the vtkAnimSegRigFit filter.

    The animation is segmented into ``bones`` parts with the default pipeline
    (vtkAnimSegSegmentation, with ``refine_iterations`` rounds of boundary refinement: 0, the merge
    tree's cut, as ``animseg rig`` does, since the weight fit re-decides the boundary vertices'
    influences) unless ``segment_id`` names a point array of ``series`` that already holds a
    segmentation. The filter's outputs are the rest mesh with ``JointIndices`` /
    ``JointWeights`` (``GetRestMesh()``), the bones (``GetBoneTable()``) and the per-frame
    transforms (``GetTransformTable()``); ``GetERMS()`` / ``GetScaleFreeERMS()`` give the fitted
    skinning error. With ``output`` the rig is also written there as ``.glb`` (``fps`` 0: the
    series' time values as seconds). ``rest`` is the rest pose (default: the first pose). The
    input is not modified.
    """
    if int(bones) < 1:
        raise ValueError(f"bones must be at least 1, got {bones}")
    if not 1 <= int(influences) <= 4:
        raise ValueError(f"influences must be in 1..4, got {influences}")
    if int(iterations) < 0:
        raise ValueError(f"iterations must be 0 or more, got {iterations}")
    if int(refine_iterations) < 0:
        raise ValueError(f"refine_iterations must be 0 or more, got {refine_iterations}")
    require_series(series)
    require_pose(rest)
    fit = vtkAnimSegRigFit()
    if segment_id is None:
        seg = vtkAnimSegSegmentation()
        seg.SetInputDataObject(0, series)
        if rest is not None:
            seg.SetRestPoseData(rest)
        seg.SetNumberOfSegments(int(bones))
        seg.SetNumberOfRefinementIterations(int(refine_iterations))
        run_stage(seg, "segmentation")
        fit.SetInputDataObject(0, seg.GetOutputDataObject(0))
    else:
        fit.SetInputDataObject(0, series)
        fit.SetSegmentArrayName(str(segment_id))
    if rest is not None:
        fit.SetRestPoseData(rest)
    fit.SetNumberOfBones(int(bones))
    fit.SetMaxInfluences(int(influences))
    fit.SetNumberOfIterations(int(iterations))
    fit.SetRootSegment(int(root))
    run_stage(fit, "rig fit")
    if output is not None:
        writer = vtkAnimSegGLTFRigWriter()
        writer.SetRigConnection(fit)
        writer.SetFileName(str(output))
        writer.SetFramesPerSecond(float(fps))
        run_stage(writer)  # the writer's message names the file
    return fit
