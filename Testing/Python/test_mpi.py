"""Several processes: `mpirun -np R animseg segment` and `mpirun -np R python3 script.py` give
exactly the single-process segmentation (the poses dealt round robin, the over-segmentation
reduced, process 0 running the last stage). Skipped where mpirun is absent."""

import json
import os
import pathlib
import shutil
import subprocess
import sys

import pytest

MPIRUN = shutil.which("mpirun")
pytestmark = pytest.mark.skipif(MPIRUN is None, reason="mpirun is absent (apt-get install openmpi-bin)")

# Open MPI refuses to start as root unless told; CI runs as root. 3 processes on 2 cores need
# --oversubscribe.
MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")

SCRIPT = """
import json, sys
import animseg
controller = animseg.mpi_controller()
result = animseg.segment_streamed(sys.argv[1], method=sys.argv[2], segments=int(sys.argv[3]))
array = result.GetPointData().GetArray("SegmentId")
labels = [int(array.GetValue(i)) for i in range(array.GetNumberOfTuples())]
with open(sys.argv[4] + f".{controller.GetLocalProcessId()}", "w") as out:
    json.dump({"processes": controller.GetNumberOfProcesses(), "labels": labels}, out)
"""


def _mpirun(processes, *command):
    return subprocess.run([MPIRUN, "--oversubscribe", "-np", str(processes), *map(str, command)],
                          capture_output=True, text=True, timeout=900, env=MPI_ENV)


def _segment_ids(vtp):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(vtp))
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetArray("SegmentId")).tolist()


@pytest.fixture(scope="module")
def animations(tmp_path_factory, shared_data_or_none):
    """The synthetic animation (always) and the horse (when the shared data is present), each
    with its segment count."""
    import animseg
    folder = tmp_path_factory.mktemp("mpi") / "synthetic"
    source = animseg.vtkAnimSegSyntheticAnimationSource()
    source.SetNumberOfPoses(10)
    source.Update()
    animseg.write(source.GetOutputDataObject(0), folder, rest=source.GetOutputDataObject(1))
    found = [(folder, 8)]
    if shared_data_or_none is not None:
        found.append((shared_data_or_none / "horse-gallop", 18))
    return found


@pytest.fixture(scope="module")
def shared_data_or_none():
    path = os.environ.get("ANIMSEG_SHARED_DATA", "")
    return pathlib.Path(path) if path and os.path.isdir(path) else None


@pytest.mark.parametrize("method", ["faithful", "default"])
def test_mpirun_segment_equals_one_process(animseg_executable, animations, tmp_path, method):
    for index, (animation, segments) in enumerate(animations):
        single = subprocess.run([str(animseg_executable), "segment", str(animation), "--stream",
                                 "--method", method, "--segments", str(segments), "--output",
                                 str(tmp_path / f"single{index}"), "--quiet"],
                                capture_output=True, text=True, timeout=900)
        assert single.returncode == 0, single.stderr
        expected = _segment_ids(tmp_path / f"single{index}" / "segmentation.vtp")
        for processes in (2, 3):
            out = tmp_path / f"np{processes}-{index}"
            result = _mpirun(processes, animseg_executable, "segment", animation, "--method",
                             method, "--segments", segments, "--output", out)
            assert result.returncode == 0, result.stdout + result.stderr
            assert f"over {processes} processes" in result.stderr
            assert _segment_ids(out / "segmentation.vtp") == expected, (animation, processes)


def test_mpirun_python_equals_one_process(animations, tmp_path):
    script = tmp_path / "segment_mpi.py"
    script.write_text(SCRIPT)
    animation, segments = animations[-1]
    outputs = {}
    for processes in (1, 2, 3):
        prefix = tmp_path / f"labels{processes}"
        result = _mpirun(processes, sys.executable, script, animation, "faithful", segments, prefix)
        assert result.returncode == 0, result.stdout + result.stderr
        for rank in range(processes):
            data = json.loads((tmp_path / f"labels{processes}.{rank}").read_text())
            assert data["processes"] == processes
            outputs[(processes, rank)] = data["labels"]
    # Every process of every run holds the single-process result.
    assert all(labels == outputs[(1, 0)] for labels in outputs.values())


def test_other_commands_refuse_several_processes(animseg_executable, animations):
    result = _mpirun(2, animseg_executable, "info", animations[0][0])
    assert result.returncode != 0
    assert "only 'segment' runs on several processes" in result.stderr
