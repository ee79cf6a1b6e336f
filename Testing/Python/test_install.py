"""Installability: `cmake --install` gives a find_package(AnimSeg)-able package, and
`pip install .` works into a venv made with --system-site-packages (Debian's vtk)."""

import os
import pathlib
import subprocess
import sys
import textwrap

import pytest

CONSUMER_CMAKE = textwrap.dedent("""\
    cmake_minimum_required(VERSION 3.16)
    project(Consumer CXX)
    find_package(AnimSeg REQUIRED)
    add_executable(consumer consumer.cxx)
    target_link_libraries(consumer PRIVATE AnimSeg::Segmentation AnimSeg::Core)
    vtk_module_autoinit(TARGETS consumer MODULES AnimSeg::Segmentation AnimSeg::Core)
""")

CONSUMER_SOURCE = textwrap.dedent("""\
    #include "vtkAnimSegSegmentation.h"
    #include "vtkAnimSegSyntheticAnimationSource.h"
    #include "vtkNew.h"
    #include <iostream>
    int main()
    {
      vtkNew<vtkAnimSegSyntheticAnimationSource> source;
      source->SetNumberOfPoses(6);
      vtkNew<vtkAnimSegSegmentation> segmentation;
      segmentation->SetInputConnection(0, source->GetOutputPort(0));
      segmentation->SetRestPoseConnection(source->GetOutputPort(1));
      segmentation->SetNumberOfSegments(10);
      segmentation->Update();
      std::cout << "segments " << segmentation->GetReachedSegments() << std::endl;
      return segmentation->GetReachedSegments() == 10 ? 0 : 1;
    }
""")


def _run(command, **kwargs):
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True,
                            timeout=3000, **kwargs)
    assert result.returncode == 0, f"{command}\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}"
    return result


def test_cmake_install_and_find_package(tmp_path):
    build = pathlib.Path(os.environ["ANIMSEG_BINARY_DIR"])
    prefix = tmp_path / "prefix"
    _run(["cmake", "--install", build, "--prefix", prefix])
    # `animseg benchmark` runs the benchmark program installed beside it.
    benchmark = _run([prefix / "bin" / "animseg", "benchmark", "--help"])
    assert benchmark.stdout.startswith("usage: animseg benchmark")
    consumer = tmp_path / "consumer"
    consumer.mkdir()
    (consumer / "CMakeLists.txt").write_text(CONSUMER_CMAKE)
    (consumer / "consumer.cxx").write_text(CONSUMER_SOURCE)
    _run(["cmake", "-S", consumer, "-B", consumer / "build", "-G", "Ninja",
          f"-DCMAKE_PREFIX_PATH={prefix}"])
    _run(["cmake", "--build", consumer / "build"])
    result = _run([consumer / "build" / "consumer"])
    assert "segments 10" in result.stdout


def test_pip_install_into_a_system_site_packages_venv(tmp_path, source_dir):
    wheels = os.environ.get("ANIMSEG_WHEEL_DIR", "")
    if not wheels or not any(pathlib.Path(wheels).glob("scikit_build_core*")):
        pytest.skip("no scikit-build-core wheel in ANIMSEG_WHEEL_DIR (Utilities/setup.sh fetches it)")
    venv = tmp_path / "venv"
    _run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", venv])
    python = venv / "bin" / "python"
    env = dict(os.environ, CMAKE_BUILD_PARALLEL_LEVEL=str(os.cpu_count() or 2))
    env.pop("PYTHONPATH", None)
    _run([python, "-m", "pip", "install", "--no-index", "--find-links", wheels,
          "--config-settings=build-dir=" + str(tmp_path / "wheel-build"), source_dir], env=env)
    check = _run([python, "-c", textwrap.dedent("""\
        import animseg, vtk
        s = animseg.vtkAnimSegSyntheticAnimationSource(); s.SetNumberOfPoses(4); s.Update()
        out = animseg.segment(s.GetOutputDataObject(0), s.GetOutputDataObject(1), segments=10)
        print(animseg.__file__, animseg.number_of_poses(out))
    """)], env=env, cwd=tmp_path)
    assert "site-packages" in check.stdout and check.stdout.strip().endswith(" 4")
