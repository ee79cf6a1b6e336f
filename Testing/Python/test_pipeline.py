"""animseg.segment: both presets on the synthetic animation, input untouched, clear errors."""

import animseg
import pytest


def _labels(series, name="SegmentId", pose=0):
    array = animseg.poses(series)[pose].GetPointData().GetArray(name)
    return [int(array.GetValue(i)) for i in range(array.GetNumberOfTuples())]


def test_default_method_reaches_the_count_and_colours(synthetic):
    frames, rest, parts = synthetic
    arrays_before = [p.GetPointData().GetNumberOfArrays() for p in animseg.poses(frames)]
    result = animseg.segment(frames, rest, segments=parts)
    assert len(set(_labels(result))) == parts
    colors = animseg.poses(result)[3].GetPointData().GetArray("SegmentColor")
    assert colors is not None and colors.GetNumberOfComponents() == 3
    assert [p.GetPointData().GetNumberOfArrays() for p in animseg.poses(frames)] == arrays_before


def test_default_method_recovers_the_true_parts(synthetic):
    frames, rest, parts = synthetic
    result = animseg.segment(frames, rest, segments=parts, colors=False)
    truth = _labels(result, "TruePartId")
    found = _labels(result)
    # Each segment's majority true part: distinct for all segments, and it covers >= 95% of the
    # vertices (the adjusted Rand index itself is tested in C++).
    counts = {}
    for t, f in zip(truth, found):
        counts.setdefault(f, {}).setdefault(t, 0)
        counts[f][t] += 1
    majority = {f: max(c, key=c.get) for f, c in counts.items()}
    assert len(set(majority.values())) == parts
    agreeing = sum(1 for t, f in zip(truth, found) if majority[f] == t)
    assert agreeing >= 0.95 * len(truth)


def _skinning_error(result, rest):
    scorer = animseg.vtkAnimSegSkinningError()
    scorer.SetInputDataObject(0, result)
    scorer.SetRestPoseData(rest)
    scorer.Update()
    return scorer.GetOutputDataObject(0).GetFieldData().GetArray("ERMS").GetValue(0)


def test_vertex_tree_limit(synthetic):
    """The trees from single vertices (on by default for this small mesh) never raise the error;
    a limit of 0 turns them off; a negative limit is an error."""
    frames, rest, parts = synthetic
    for count in (parts, parts + 3):
        with_trees = animseg.segment(frames, rest, segments=count, colors=False)
        without = animseg.segment(frames, rest, segments=count, colors=False, vertex_tree_limit=0)
        assert len(set(_labels(without))) == count
        assert _skinning_error(with_trees, rest) <= _skinning_error(without, rest) * (1 + 1e-12)
    assert animseg.vtkAnimSegSegmentation().GetVertexTreeMemoryLimit() == 64.0
    with pytest.raises(ValueError, match="VertexTreeMemoryLimit must be 0 or more MiB"):
        animseg.segment(frames, rest, vertex_tree_limit=-1)


def test_alternative_groupings(synthetic):
    """The regrouped last merge and the spectral grouping (on by default) never raise the error;
    alternative_groupings=False turns them off, in the in-memory and the streamed filters."""
    frames, rest, parts = synthetic
    for count in (parts - 1, parts, parts + 3):
        with_them = animseg.segment(frames, rest, segments=count, colors=False)
        without = animseg.segment(frames, rest, segments=count, colors=False,
                                  alternative_groupings=False)
        assert len(set(_labels(without))) == count
        assert _skinning_error(with_them, rest) <= _skinning_error(without, rest) * (1 + 1e-12)
    assert animseg.vtkAnimSegSegmentation().GetAlternativeGroupings()
    assert animseg.vtkAnimSegStreamedSegmentation().GetAlternativeGroupings()


def test_faithful_method_with_h(synthetic):
    frames, rest, _ = synthetic
    result = animseg.segment(frames, rest, method="faithful", h=0.4, colors=False)
    assert len(set(_labels(result))) >= 1


def test_bad_arguments_raise():
    with pytest.raises(ValueError, match="method must be one of default, faithful, got 'magic'"):
        animseg.segment(None, method="magic")
    with pytest.raises(ValueError, match="mode must be one of offline, realtime, variable"):
        animseg.segment(None, mode="sideways")
    with pytest.raises(ValueError, match="faithful"):
        animseg.segment(None, h=0.5)
    with pytest.raises(ValueError, match="either h or segments"):
        animseg.segment(None, method="faithful", h=0.5, segments=10)
    with pytest.raises(ValueError, match="variable needs the faithful method"):
        animseg.segment(None, mode="variable")
    # Every fault at once, in one line.
    with pytest.raises(ValueError) as raised:
        animseg.segment(None, clusters=-1, refine_iterations=-1, vertex_tree_limit=-1)
    assert str(raised.value).count(";") == 2 and "\n" not in str(raised.value)
    with pytest.raises(ValueError, match="rotation angle or vector"):
        animseg.pipeline.configure(animseg.vtkAnimSegStreamedSegmentation(), feature="stretch")


def test_settings_have_one_set_of_defaults():
    """Both whole-method filters start from the kernel's defaults, which the stage filters of
    the default method share."""
    memory = animseg.vtkAnimSegSegmentation()
    streamed = animseg.vtkAnimSegStreamedSegmentation()
    merge = animseg.vtkAnimSegMotionMerge()
    for getter in ["GetMethod", "GetFeature", "GetNumberOfClusters", "GetClusteringMethod",
                   "GetNumberOfSegments", "GetH", "GetOverSegmentationMode", "GetUsePoseStage",
                   "GetNumberOfRefinementIterations", "GetVertexTreeMemoryLimit",
                   "GetAlternativeGroupings"]:
        assert getattr(memory, getter)() == getattr(streamed, getter)(), getter
    for getter in ["GetNumberOfSegments", "GetNumberOfRefinementIterations",
                   "GetVertexTreeMemoryLimit", "GetAlternativeGroupings"]:
        assert getattr(merge, getter)() == getattr(memory, getter)(), getter
    assert memory.GetNumberOfSegments() == 18 and memory.GetH() == 0.5
    assert memory.GetMethod() == animseg.vtkAnimSegSegmentation.DEFAULT
    assert memory.CheckSettings() == ""
    assert animseg.vtkAnimSegMethodAlgorithm.GetChoiceValue("feature", "auto") == \
        animseg.vtkAnimSegMethodAlgorithm.FEATURE_BY_METHOD


def test_view_renders_off_screen(tmp_path, synthetic):
    frames, rest, parts = synthetic
    viewer = animseg.view(frames, rest, segments=parts, screenshot=tmp_path / "shot.png")
    assert (tmp_path / "shot.png").stat().st_size > 1000
    assert viewer.GetNumberOfSegments() == parts
    viewer.SetResolution(parts + 3)
    assert viewer.GetNumberOfSegments() == parts + 3


@pytest.mark.parametrize("method", ["default", "faithful"])
def test_streamed_segmentation_equals_the_in_memory_one(synthetic, tmp_path, method):
    frames, rest, parts = synthetic
    animseg.write(frames, tmp_path / "series", rest=rest)
    whole = animseg.segment(frames, rest, method=method, segments=parts, colors=False)
    streamed = animseg.segment_streamed(tmp_path / "series", method=method, segments=parts)
    array = streamed.GetPointData().GetArray("SegmentId")
    assert [int(array.GetValue(i)) for i in range(array.GetNumberOfTuples())] == _labels(whole)
    with pytest.raises(ValueError, match="faithful"):
        animseg.segment_streamed(tmp_path / "series", h=0.2)
    with pytest.raises(animseg.AnimSegError, match="reading"):
        animseg.segment_streamed(tmp_path / "missing")
