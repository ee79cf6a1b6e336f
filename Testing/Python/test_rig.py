"""The rig: animseg.rig() and `animseg rig`, on the synthetic animation."""

import json
import struct
import subprocess

import animseg
import pytest
from animseg import AnimSegError


def run(executable, *args):
    return subprocess.run([str(executable), *map(str, args)], capture_output=True, text=True,
                          timeout=600)


def glb_json(path):
    """The JSON chunk of a .glb file."""
    data = path.read_bytes()
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF" and version == 2 and length == len(data)
    chunk_length, chunk_type = struct.unpack_from("<I4s", data, 12)
    assert chunk_type == b"JSON"
    return json.loads(data[20:20 + chunk_length])


def test_rig_of_the_true_parts_writes_a_skinned_glb(tmp_path, synthetic):
    frames, rest, parts = synthetic
    output = tmp_path / "rig.glb"
    fit = animseg.rig(frames, parts, output=output, rest=rest, segment_id="TruePartId")
    assert fit.GetFittedNumberOfBones() == parts
    assert 0.0 <= fit.GetERMS() <= fit.GetInitialERMS()
    mesh = fit.GetRestMesh()
    weights = mesh.GetPointData().GetArray("JointWeights")
    for v in range(0, mesh.GetNumberOfPoints(), 7):
        assert abs(sum(weights.GetComponent(v, i) for i in range(4)) - 1.0) < 1e-6
    assert fit.GetBoneTable().GetNumberOfRows() == parts
    document = glb_json(output)
    assert len(document["skins"][0]["joints"]) == parts
    assert len(document["animations"][0]["channels"]) == 2 * parts
    attributes = document["meshes"][0]["primitives"][0]["attributes"]
    assert {"POSITION", "NORMAL", "JOINTS_0", "WEIGHTS_0"} <= set(attributes)
    assert document["accessors"][attributes["POSITION"]]["count"] == rest.GetNumberOfPoints()


def test_rig_segments_first_and_reports_bad_input(tmp_path, synthetic):
    frames, rest, parts = synthetic
    fit = animseg.rig(frames, parts, rest=rest)
    assert fit.GetFittedNumberOfBones() == parts
    refined = animseg.rig(frames, parts, rest=rest, refine_iterations=10)
    assert refined.GetFittedNumberOfBones() == parts
    with pytest.raises(ValueError, match="bones"):
        animseg.rig(frames, 0, rest=rest)
    with pytest.raises(ValueError, match="refine_iterations"):
        animseg.rig(frames, parts, rest=rest, refine_iterations=-1)
    with pytest.raises(AnimSegError, match="bones requested but the segmentation has"):
        animseg.rig(frames, parts + 1, rest=rest, segment_id="TruePartId")
    with pytest.raises(AnimSegError, match="cannot write rig"):
        animseg.rig(frames, parts, rest=rest, segment_id="TruePartId",
                    output=tmp_path / "no-such-folder" / "rig.glb")


@pytest.fixture()
def series_folder(tmp_path, synthetic):
    frames, rest, parts = synthetic
    animseg.write(frames, tmp_path / "animation", rest=rest)
    return tmp_path / "animation", parts


def test_cli_rig_writes_the_file_and_a_json_report(animseg_executable, series_folder, tmp_path):
    folder, parts = series_folder
    output = tmp_path / "rig.glb"
    report = tmp_path / "rig.json"
    result = run(animseg_executable, "rig", folder, "--bones", parts, "--output", output,
                 "--iterations", 3, "--json", report)
    assert result.returncode == 0, result.stderr
    assert f"bones:           {parts}" in result.stdout
    assert "E_RMS:" in result.stdout and "total" in result.stdout
    figures = json.loads(report.read_text())
    assert figures["bones"] == parts and figures["iterations"] == 3
    assert 0.0 <= figures["erms"] <= figures["initial_erms"]
    assert figures["total_seconds"] > 0.0
    assert len(glb_json(output)["skins"][0]["joints"]) == parts


def test_cli_rig_errors(animseg_executable, series_folder, tmp_path):
    folder, parts = series_folder
    missing = run(animseg_executable, "rig", folder, "--output", tmp_path / "x.glb")
    assert missing.returncode == 2 and "--bones" in missing.stderr
    bad = run(animseg_executable, "rig", folder, "--bones", parts, "--influences", 5,
              "--output", tmp_path / "x.glb")
    assert bad.returncode == 2 and "--influences" in bad.stderr
    target = tmp_path / "no-such-folder" / "rig.glb"
    unwritable = run(animseg_executable, "rig", folder, "--bones", parts, "--output", target)
    assert unwritable.returncode == 2 and "cannot write rig" in unwritable.stderr
    assert not target.parent.exists()
    assert not (tmp_path / "x.glb").exists()
