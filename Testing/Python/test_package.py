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
    with pytest.raises(animseg.AnimSegError, match="does not exist"):
        animseg.read(tmp_path / "missing")


def test_validate_reports_the_fault(synthetic):
    frames, rest, _ = synthetic
    assert animseg.validate(frames, rest) == ""
    assert "at least 20" in animseg.validate(frames, rest, minimum_poses=20)


def _tetrahedron_vtk(bad_index):
    """A legacy VTK tetrahedron whose triangle 2 ends with `bad_index` (the issue's reproducer)."""
    return (
        "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
        "0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 4 16\n3 0 2 1\n3 0 1 3\n"
        f"3 1 2 {bad_index}\n3 0 3 2\n"
    )


@pytest.mark.parametrize("bad_index", [4, -1, 100000])
def test_read_rejects_out_of_range_point_ids_naming_the_file(tmp_path, bad_index):
    for k in (1, 2):
        (tmp_path / f"000{k}.vtk").write_text(_tetrahedron_vtk(bad_index))
    with pytest.raises(animseg.AnimSegError) as error:
        animseg.read(tmp_path)
    assert "0001.vtk" in str(error.value)
    assert f"refers to point {bad_index}" in str(error.value)


@pytest.mark.parametrize("bad_index", [4, -1, 100000])
def test_validate_rejects_out_of_range_point_ids_built_in_python(bad_index):
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkMultiBlockDataSet, vtkPolyData

    points = vtkPoints()
    for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]:
        points.InsertNextPoint(p)
    cells = vtkCellArray()
    for triangle in [(0, 2, 1), (0, 1, 3), (1, 2, bad_index), (0, 3, 2)]:
        cells.InsertNextCell(3, triangle)
    series = vtkMultiBlockDataSet()
    for i in range(2):
        pose = vtkPolyData()
        pose.SetPoints(points)
        pose.SetPolys(cells)
        series.SetBlock(i, pose)
    fault = animseg.validate(series)
    assert f"pose 0: triangle 2 (vertices 1, 2, {bad_index}) refers to vertex {bad_index}" in fault


def test_thread_count_is_global():
    before = animseg.get_number_of_threads()
    try:
        animseg.set_number_of_threads(1)
        assert animseg.get_number_of_threads() == 1
    finally:
        animseg.set_number_of_threads(before)


def test_huge_thread_counts_are_clamped_with_a_warning():
    before = animseg.get_number_of_threads()
    most = animseg.vtkAnimSegPoseSeriesAlgorithm.GetMaximumNumberOfThreads()
    try:
        with pytest.warns(RuntimeWarning, match="using %d" % most):
            animseg.set_number_of_threads(100000)
        assert animseg.get_number_of_threads() == most
        with pytest.raises(ValueError):
            animseg.set_number_of_threads(-1)
    finally:
        animseg.set_number_of_threads(before)


def _failing_segmentations(frames, rest):
    """Calls that must raise, with the text the error must contain."""
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet, vtkPolyData

    small_rest = vtkPolyData()
    small_rest.DeepCopy(rest)
    points = small_rest.GetPoints()
    points.SetNumberOfPoints(points.GetNumberOfPoints() - 1)
    nan_series = vtkMultiBlockDataSet()
    nan_series.SetNumberOfBlocks(frames.GetNumberOfBlocks())
    for i, pose in enumerate(animseg.poses(frames)):
        copy = vtkPolyData()
        copy.DeepCopy(pose)
        nan_series.SetBlock(i, copy)
    animseg.poses(nan_series)[3].GetPoints().SetPoint(9, float("nan"), 0.0, 0.0)
    return [
        (dict(series=frames, rest=rest, segments=0), ValueError, "NumberOfSegments >= 1"),
        (dict(series=frames, rest=rest, segments=10**6), animseg.AnimSegError, "1000000"),
        (dict(series=frames, rest=small_rest), animseg.AnimSegError, "points"),
        (dict(series=nan_series, rest=rest), animseg.AnimSegError, "non-finite"),
        (dict(series=None), TypeError, "vtkMultiBlockDataSet"),
        (dict(series=frames, rest="rest.obj"), TypeError, "vtkPolyData"),
    ]


def test_failing_calls_raise_one_line_and_print_nothing(synthetic, capfd):
    frames, rest, _ = synthetic
    for arguments, error, text in _failing_segmentations(frames, rest):
        with pytest.raises(error, match=text) as raised:
            animseg.segment(**arguments)
        assert "\n" not in str(raised.value), str(raised.value)
    with pytest.raises(animseg.AnimSegError, match="does not exist"):
        animseg.read("nothere")
    printed = capfd.readouterr()
    # VTK's own error log is captured into the exceptions.
    assert "ERROR" not in printed.err and "vtkInformation" not in printed.err, printed.err
