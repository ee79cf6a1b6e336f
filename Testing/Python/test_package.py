"""The Python package: every class importable, read/write helpers, validation, threads."""

import animseg
import pytest


def test_exposes_the_filters():
    for name in [
        "vtkAnimSegPoseSeries",
        "vtkAnimSegPoseSeriesToTimeSteps",
        "vtkAnimSegSequenceReader",
        "vtkAnimSegSeriesWriter",
        "vtkAnimSegSyntheticAnimationSource",
        "vtkAnimSegPoseFeature",
        "vtkAnimSegPoseClustering",
        "vtkAnimSegOverSegmentation",
        "vtkAnimSegCleaning",
        "vtkAnimSegMotionMerge",
        "vtkAnimSegBoundaryRefinement",
        "vtkAnimSegColorPropagation",
        "vtkAnimSegSkinningError",
        "vtkAnimSegGlobalSegmentation",
        "vtkAnimSegSegmentation",
        "vtkAnimSegRigFit",
        "vtkAnimSegGLTFRigWriter",
    ]:
        assert hasattr(animseg, name), name
        getattr(animseg, name)()  # constructible


def test_write_then_read_round_trip(tmp_path, synthetic):
    frames, rest, _ = synthetic
    animseg.write(frames, tmp_path / "out", rest=rest)
    again, again_rest = animseg.read(tmp_path / "out", with_rest=True)
    assert animseg.number_of_poses(again) == animseg.number_of_poses(frames) == 12
    first, first_again = animseg.poses(frames)[0], animseg.poses(again)[0]
    assert first_again.GetNumberOfPoints() == first.GetNumberOfPoints()
    assert first_again.GetPoint(17) == pytest.approx(first.GetPoint(17))
    assert again_rest.GetPoint(5) == pytest.approx(rest.GetPoint(5))
    assert first_again.GetPointData().GetArray("TruePartId") is not None


def test_read_errors_name_the_file(tmp_path):
    with pytest.raises(animseg.series.AnimSegError, match="does not exist"):
        animseg.read(tmp_path / "missing")


def test_validate_reports_the_fault(synthetic):
    frames, rest, _ = synthetic
    assert animseg.validate(frames, rest) == ""
    assert "at least 20" in animseg.validate(frames, rest, minimum_poses=20)


def test_thread_count_is_global():
    before = animseg.get_number_of_threads()
    try:
        animseg.set_number_of_threads(1)
        assert animseg.get_number_of_threads() == 1
    finally:
        animseg.set_number_of_threads(before)
