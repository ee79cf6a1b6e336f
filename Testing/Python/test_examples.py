"""The examples under Examples/ run as documented."""

import os
import pathlib
import subprocess
import sys

import pytest


def test_python_example_segments_and_renders(tmp_path, source_dir):
    png = tmp_path / "example.png"
    result = subprocess.run(
        [sys.executable, str(source_dir / "Examples" / "Python" / "segment_animation.py"),
         "--segments", "10", "--output", str(tmp_path / "out"), "--png", str(png)],
        capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    assert "10 segments" in result.stdout
    assert (tmp_path / "out" / "series.pvd").is_file()
    import vtk
    reader = vtk.vtkPNGReader()
    reader.SetFileName(str(png))
    reader.Update()
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    colours = {scalars.GetTuple(i)[:3] for i in range(0, scalars.GetNumberOfTuples(), 7)}
    assert len(colours) > 10, "the rendered image is blank"


def test_cxx_example_runs(tmp_path):
    binary = pathlib.Path(os.environ.get("ANIMSEG_BINARY_DIR", "")) / "bin" / "SegmentAnimation"
    if not binary.exists():
        pytest.skip("the C++ example is not built")
    result = subprocess.run([str(binary), "-", str(tmp_path / "out"), "10"], capture_output=True,
                            text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    assert "re-targeted to 14 segments; the clustering ran 1 time(s)" in result.stdout
    assert (tmp_path / "out" / "series.pvd").is_file()
