"""The animseg command line: exit codes, help, and each subcommand end to end."""

import json
import re
import subprocess

import pytest

COMMANDS = ["benchmark", "demo", "evaluate", "info", "render", "rig", "segment", "synth", "view"]


def run(executable, *args):
    return subprocess.run([str(executable), *map(str, args)], capture_output=True, text=True,
                          timeout=600)


def test_usage_and_unknown_command(animseg_executable):
    assert run(animseg_executable).returncode == 2
    top = run(animseg_executable, "--help")
    assert top.returncode == 0 and "commands:" in top.stdout
    unknown = run(animseg_executable, "frobnicate")
    assert unknown.returncode == 2 and "unknown command" in unknown.stderr


@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_has_help(animseg_executable, command):
    result = run(animseg_executable, command, "--help")
    assert result.returncode == 0
    assert result.stdout.startswith(f"usage: animseg {command}")
    assert "--threads" in result.stdout


@pytest.fixture(scope="module")
def demo_output(animseg_executable, tmp_path_factory):
    out = tmp_path_factory.mktemp("demo") / "out"
    result = run(animseg_executable, "demo", "--output", out, "--poses", "12")
    assert result.returncode == 0, result.stderr
    return out, result.stdout


def test_demo_recovers_the_parts(demo_output):
    out, stdout = demo_output
    assert (out / "series.pvd").is_file() and (out / "rest.vtp").is_file()
    line = next(l for l in stdout.splitlines() if l.startswith("adjusted Rand index"))
    assert float(line.split(":")[1].split()[0]) >= 0.95


def test_info_describes_a_valid_animation(animseg_executable, demo_output):
    out, _ = demo_output
    result = run(animseg_executable, "info", out, "--quiet")
    assert result.returncode == 0, result.stderr
    assert "poses:       12" in result.stdout
    assert "valid:       yes" in result.stdout
    assert "rest.vtp" in result.stdout
    assert result.stderr == ""


def test_segment_writes_the_series_and_a_json_report(animseg_executable, demo_output, tmp_path):
    out, _ = demo_output
    report = tmp_path / "report.json"
    result = run(animseg_executable, "segment", out, "--segments", "7", "--output",
                 tmp_path / "seg", "--json", report, "--quiet")
    assert result.returncode == 0, result.stderr
    data = json.loads(report.read_text())
    assert data["reached_segments"] == 7
    assert set(data["stage_seconds"]) >= {"feature", "clustering", "motion merge"}
    assert (tmp_path / "seg" / "series.pvd").is_file()
    faithful = run(animseg_executable, "segment", out, "--method", "faithful", "--h", "0.3",
                   "--output", tmp_path / "faithful", "--quiet")
    assert faithful.returncode == 0, faithful.stderr
    assert "used h:          0.3" in faithful.stdout


@pytest.mark.parametrize("arguments, message", [
    (["segment", "/nonexistent/animation", "--output", "x"], "does not exist"),
    (["segment", "IN", "--segments", "0", "--output", "x"], "--segments must be at least 1"),
    (["segment", "IN", "--h", "0.5", "--output", "x"], "faithful"),
    (["segment", "IN"], "--output DIR is required"),
    (["segment", "IN", "--mode", "sideways", "--output", "x"], "--mode must be one of"),
    (["segment", "IN", "--vertex-tree-limit", "-1", "--output", "x"],
     "--vertex-tree-limit must be 0 or more"),
    (["info"], "missing INPUT"),
    (["info", "IN", "--bogus"], "unknown option --bogus"),
    (["demo", "--threads", "-1"], "--threads"),
    (["synth", "--poses", "2", "--output", "x"], "--vertices N, --poses K and --output DIR are required"),
    (["synth", "--vertices", "5000", "--poses", "0", "--output", "x"], "NumberOfPoses 0"),
    (["synth", "--vertices", "10", "--poses", "2", "--output", "x"], "below the smallest quadruped"),
    (["synth", "--vertices", "1e6", "--poses", "2", "--output", "x"], "--vertices needs an integer"),
    (["synth", "--vertices", "99999999999", "--poses", "2", "--output", "x"], "--vertices needs an integer"),
    (["synth", "--vertices", "900000000", "--poses", "2", "--output", "x"], "beyond the largest"),
    (["synth", "--vertices", "5000", "--poses", "2", "--output", "x", "--shape", "cube"], "--shape must be one of"),
    (["synth", "--vertices", "5000", "--poses", "2", "--output", "x", "--parts", "70", "--shape", "chain"], "NumberOfParts 70"),
    (["synth", "--vertices", "5000", "--poses", "2", "--output", "x", "--noise", "2"], "NoiseAmplitude 2"),
    (["synth", "--vertices", "5000", "--poses", "2", "--output", "x", "--compressor", "zip"], "--compressor must be one of"),
    (["synth", "--vertices", "5000", "--poses", "2", "--output", "/nonexistent/x"], "does not exist"),
])
def test_bad_input_gives_one_message_and_exit_code_2(animseg_executable, demo_output, arguments,
                                                       message):
    out, _ = demo_output
    arguments = [str(out) if a == "IN" else a for a in arguments]
    result = run(animseg_executable, *arguments, "--quiet")
    assert result.returncode == 2, result.stdout + result.stderr
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr


def test_a_malformed_frame_is_named(animseg_executable, tmp_path):
    frames = tmp_path / "frames"
    frames.mkdir()
    (frames / "1.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    (frames / "2.obj").write_text("v 0 0 0\nv 1 0 zero\nf 1 2 3\n")
    result = run(animseg_executable, "info", frames, "--quiet")
    assert result.returncode == 2
    assert "2.obj" in result.stderr


def test_info_on_the_shared_horse(animseg_executable, shared_data):
    result = run(animseg_executable, "info", shared_data / "horse-gallop", "--quiet")
    assert result.returncode == 0, result.stderr
    assert "poses:       48" in result.stdout
    assert "vertices:    8431" in result.stdout
    assert "triangles:   16843" in result.stdout
    assert "rest.obj" in result.stdout


def _distinct_colours(png):
    import vtk
    reader = vtk.vtkPNGReader()
    reader.SetFileName(str(png))
    reader.Update()
    scalars = reader.GetOutput().GetPointData().GetScalars()
    return {scalars.GetTuple(i)[:3] for i in range(0, scalars.GetNumberOfTuples(), 5)}


def test_render_makes_a_contact_sheet_of_resolutions(animseg_executable, demo_output, tmp_path):
    out, _ = demo_output
    sheet = tmp_path / "sheet.png"
    result = run(animseg_executable, "render", out, "--segments", "4", "10", "--output", sheet,
                 "--size", "200", "--quiet")
    assert result.returncode == 0, result.stderr
    assert "(2 panels)" in result.stdout
    assert len(_distinct_colours(sheet)) > 8


def test_view_saves_a_screenshot(animseg_executable, demo_output, tmp_path):
    out, _ = demo_output
    shot = tmp_path / "view.png"
    result = run(animseg_executable, "view", out, "--segments", "6", "--screenshot", shot,
                 "--quiet")
    assert result.returncode == 0, result.stderr
    assert "6" in result.stdout
    assert len(_distinct_colours(shot)) > 5


def test_evaluate_scores_a_segmentation(animseg_executable, demo_output, tmp_path):
    out, _ = demo_output
    result = run(animseg_executable, "segment", out, "--segments", "10", "--output",
                 tmp_path / "seg", "--quiet")
    assert result.returncode == 0, result.stderr
    scored = run(animseg_executable, "evaluate", out, tmp_path / "seg", "--quiet")
    assert scored.returncode == 0, scored.stderr
    assert "connected:             yes" in scored.stdout
    assert "E_RMS affine" in scored.stdout


def _segment_ids(vtp):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(vtp))
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetArray("SegmentId")).tolist()


@pytest.mark.parametrize("method, options", [
    ("default", []), ("default", ["--vertex-tree-limit", "0"]),
    ("default", ["--no-alternative-groupings"]), ("default", ["--feature", "angle"]),
    ("faithful", ["--mode", "realtime"]), ("faithful", [])])
def test_streamed_segment_equals_the_in_memory_run(animseg_executable, demo_output, tmp_path,
                                                   method, options):
    out, _ = demo_output
    whole = run(animseg_executable, "segment", out, "--method", method, "--segments", "8",
                *options, "--output", tmp_path / "whole", "--quiet")
    assert whole.returncode == 0, whole.stderr
    report = tmp_path / "streamed.json"
    streamed = run(animseg_executable, "segment", out, "--method", method, "--segments", "8",
                   *options, "--stream", "--output", tmp_path / "streamed", "--json", report)
    assert streamed.returncode == 0, streamed.stderr
    assert "poses 12/12" in streamed.stderr
    data = json.loads(report.read_text())
    assert data["streamed"] == 1 and data["poses"] == 12
    first_pose = sorted((tmp_path / "whole" / "frames").glob("*.vtp"))[0]
    assert _segment_ids(tmp_path / "streamed" / "segmentation.vtp") == _segment_ids(first_pose)
    bad = run(animseg_executable, "segment", out, "--stream", "--mode", "variable",
              "--method", "faithful", "--output", tmp_path / "bad", "--quiet")
    assert bad.returncode == 2 and "--stream" in bad.stderr


def test_synth_streams_a_series_with_the_triangles_in_the_rest_pose(animseg_executable, tmp_path):
    import vtk
    out = tmp_path / "synth"
    result = run(animseg_executable, "synth", "--vertices", "6000", "--poses", "4", "--output", out,
                 "--shape", "chain", "--parts", "5", "--noise", "0.01", "--seed", "3",
                 "--compressor", "zlib", "--quiet")
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    figures = dict(line.split(":", 1) for line in result.stdout.splitlines())
    vertices, triangles = int(figures["vertices"]), int(figures["triangles"])
    assert abs(vertices - 6000) < 600 and triangles == 2 * vertices - 4
    assert int(figures["poses"]) == 4
    assert "7 files" in figures["written"] and "series.pvd" in figures["written"]  # + manifest
    frames = sorted((out / "frames").iterdir())
    assert [f.name for f in frames] == [f"series_000{k}.vtp" for k in range(4)]
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(out / "rest.vtp"))
    reader.Update()
    assert reader.GetOutput().GetNumberOfPoints() == vertices
    assert reader.GetOutput().GetNumberOfPolys() == triangles
    for frame in frames:
        reader.SetFileName(str(frame))
        reader.Update()
        pose = reader.GetOutput()
        assert pose.GetNumberOfPoints() == vertices and pose.GetNumberOfCells() == 0
        assert pose.GetPoints().GetDataType() == vtk.VTK_FLOAT
        parts = pose.GetPointData().GetArray("TruePartId")
        assert parts is not None and parts.GetRange() == (0.0, 4.0)
    assert 'timestep="3"' in (out / "series.pvd").read_text()


def test_benchmark_reports_any_named_animation(animseg_executable, tmp_path):
    data = tmp_path / "data"
    data.mkdir()
    made = run(animseg_executable, "synth", "--vertices", "800", "--poses", "8", "--parts", "6",
               "--output", data / "quadruped", "--quiet")
    assert made.returncode == 0, made.stderr
    report = tmp_path / "report"
    result = run(animseg_executable, "benchmark", "--data", data, "--animations", "quadruped",
                 "--counts", "4", "8", "--no-plots", "--output", report, "--quiet")
    assert result.returncode == 0, result.stderr
    assert "animseg: benchmark:" not in result.stderr
    figures = json.loads((report / "report.json").read_text())
    [animation] = figures["animations"]
    assert animation["name"] == "quadruped" and animation["frames"] == 8
    methods = {(row["method"], row["target"]) for row in animation["quality"]}
    for method in ("default", "faithful", "kmeans-fair", "spectral-fair", "bottomup-fair"):
        assert {(method, 4), (method, 8)} <= methods
    markdown = (report / "report.md").read_text()
    assert "### quadruped" in markdown
    assert "on the animations quadruped (given by --animations)" in markdown
    missing = run(animseg_executable, "benchmark", "--data", data, "--animations", "elsewhere",
                  "--no-plots", "--output", tmp_path / "none", "--quiet")
    assert missing.returncode == 2 and "expected elsewhere/" in missing.stderr


def test_benchmark_needs_data_and_tells_the_time_left(animseg_executable, tmp_path):
    missing = run(animseg_executable, "benchmark", "--output", tmp_path / "report")
    assert missing.returncode == 2 and "--data DIR is required" in missing.stderr
    assert not (tmp_path / "report").exists()
    data = tmp_path / "data"
    data.mkdir()
    made = run(animseg_executable, "synth", "--vertices", "800", "--poses", "8", "--parts", "6",
               "--output", data / "quadruped", "--quiet")
    assert made.returncode == 0, made.stderr
    result = run(animseg_executable, "benchmark", "--data", data, "--animations", "quadruped",
                 "--counts", "4", "--no-plots", "--output", tmp_path / "report")
    assert result.returncode == 0, result.stderr
    # 8 poses have no Table 1 configuration (24 and 48 poses): 5 quality steps, the synthetic one.
    steps = [line for line in result.stderr.splitlines() if line.endswith(" left)")
             or line.endswith("(1/6)")]
    assert steps[0] == "animseg: benchmark: quadruped, ours (Default) at 4 segments (1/6)"
    assert re.fullmatch(r"animseg: benchmark: quadruped, k-means at 4 segments "
                        r"\(3/6, (about \d+ (s|min)|a few seconds) left\)", steps[2])
    assert len(steps) == 6 and steps[-1].startswith("animseg: benchmark: synthetic animation")


def _vertex_count(executable, animation):
    info = run(executable, "info", animation, "--quiet")
    return int(next(l for l in info.stdout.splitlines() if l.startswith("vertices:")).split()[1])


def test_out_of_range_numbers_are_one_line_usage_errors(animseg_executable, demo_output, tmp_path):
    out, _ = demo_output
    for arguments in (["render", out, "--output", tmp_path / "a.png", "--size", "40000"],
                      ["rig", out, "--bones", "3", "--output", tmp_path / "r.glb",
                       "--fps", "1e-300"]):
        result = run(animseg_executable, *arguments)
        assert result.returncode == 2, result.stderr
        assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert not (tmp_path / "a.png").exists() and not (tmp_path / "r.glb").exists()


def test_a_huge_thread_count_is_clamped_and_said(animseg_executable, demo_output, tmp_path):
    out, _ = demo_output
    result = run(animseg_executable, "segment", out, "--segments", "3", "--threads", "100000",
                 "--output", tmp_path / "seg")
    assert result.returncode == 0, result.stderr
    assert "warning: --threads 100000" in result.stderr


def test_evaluate_compacts_sparse_ids_and_refuses_fractions(animseg_executable, demo_output,
                                                            tmp_path):
    out, _ = demo_output
    n = _vertex_count(animseg_executable, out)

    def evaluate(values):
        labels = tmp_path / "labels.txt"
        labels.write_text("\n".join(values) + "\n")
        return run(animseg_executable, "evaluate", out, labels)

    dense = evaluate(["0" if i < n // 2 else "1" for i in range(n)])
    sparse = evaluate(["0" if i < n // 2 else "20000000" for i in range(n)])
    assert dense.returncode == 0 and sparse.returncode == 0, sparse.stderr
    erms = [next(l for l in r.stdout.splitlines() if l.startswith("E_RMS affine"))
            for r in (dense, sparse)]
    assert erms[0] == erms[1]
    assert "ids up to 20000000" in sparse.stdout
    for bad in ("0.5", "-1", "99999999999"):
        result = evaluate([bad] + ["0"] * (n - 1))
        assert result.returncode == 2 and "is not a segment id" in result.stderr, result.stderr
