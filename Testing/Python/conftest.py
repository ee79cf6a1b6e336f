"""Shared fixtures of the Python tests: the synthetic animation, paths of the build and data."""

import os
import pathlib

import pytest


def _env_path(name):
    value = os.environ.get(name, "")
    return pathlib.Path(value) if value else None


@pytest.fixture(scope="session")
def animseg_executable():
    path = _env_path("ANIMSEG_EXECUTABLE")
    if path is None or not path.exists():
        pytest.skip("ANIMSEG_EXECUTABLE is not set (run the tests through ctest)")
    return path


@pytest.fixture(scope="session")
def source_dir():
    path = _env_path("ANIMSEG_SOURCE_DIR")
    return path if path else pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def shared_data():
    path = _env_path("ANIMSEG_SHARED_DATA")
    if path is None or not path.is_dir():
        pytest.skip("the shared animations (../shared/data) are absent")
    return path


@pytest.fixture()
def synthetic():
    """A small synthetic animation: (frames, rest, number_of_parts)."""
    import animseg

    source = animseg.vtkAnimSegSyntheticAnimationSource()
    source.SetNumberOfPoses(12)
    source.Update()
    return source.GetOutputDataObject(0), source.GetOutputDataObject(1), source.GetNumberOfParts()
