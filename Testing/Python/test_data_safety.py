"""Outputs never delete or overwrite what AnimSeg did not write (the CLI and animseg.write).

Every refusal must be exit code 2 with one line on stderr, given before any work, and leave every
input file and every foreign file byte for byte as it was (the trees are hashed before and after).
The inputs are a small generated animation (`animseg synth`: a .pvd series folder, like the
elephant's) and copies of the shared horse (a folder of OBJ frames and rest.obj) and elephant.
"""

import hashlib
import json
import os
import pathlib
import shutil
import signal
import subprocess
import time

import pytest


def run(executable, *args, timeout=600):
    return subprocess.run([str(executable), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


def tree(root):
    """Every entry under `root` (hidden ones too): relative path -> sha256 of a file, or the
    kind of a folder or link."""
    root = pathlib.Path(root)
    entries = {}
    for path in sorted(root.rglob("*")):
        name = path.relative_to(root).as_posix()
        if path.is_symlink():
            entries[name] = "link -> " + os.readlink(path)
        elif path.is_dir():
            entries[name] = "folder"
        else:
            entries[name] = hashlib.sha256(path.read_bytes()).hexdigest()
    return entries


def assert_refused(result, *phrases):
    """Exit code 2 and exactly one line on stderr holding every phrase."""
    lines = result.stderr.strip().splitlines()
    assert result.returncode == 2, result.stdout + result.stderr
    assert len(lines) == 1, result.stderr
    for phrase in phrases:
        assert phrase in lines[0], lines[0]


def hidden_siblings(folder):
    return sorted(p.name for p in pathlib.Path(folder).parent.iterdir()
                  if p.name.startswith("." + pathlib.Path(folder).name + "."))


@pytest.fixture(scope="module")
def synthetic(animseg_executable, tmp_path_factory):
    """A generated animation: a series folder (series.pvd, frames/, rest.vtp, manifest)."""
    folder = tmp_path_factory.mktemp("synthetic") / "animation"
    made = run(animseg_executable, "synth", "--vertices", "800", "--poses", "6", "--parts", "6",
               "--output", folder, "--quiet")
    assert made.returncode == 0, made.stderr
    return folder


@pytest.fixture(scope="module")
def horse(tmp_path_factory):
    """A copy of the shared horse (OBJ frames and rest.obj), skipped when absent."""
    shared = os.environ.get("ANIMSEG_SHARED_DATA", "")
    source = pathlib.Path(shared) / "horse-gallop"
    if not shared or not source.is_dir():
        pytest.skip("ANIMSEG_SHARED_DATA/horse-gallop is absent: the shared horse is not tested")
    copy = tmp_path_factory.mktemp("horse") / "horse-gallop"
    shutil.copytree(source, copy)
    return copy


# What each animation reads: INPUT, a frame and the rest file.
ANIMATIONS = {
    "synthetic": ("synthetic", "frames/series_0001.vtp", "rest.vtp"),
    "horse": ("horse", "0001.obj", "rest.obj"),
}


@pytest.fixture(params=sorted(ANIMATIONS))
def animation(request):
    """(INPUT folder, a frame file, the rest file), and the input tree's hashes."""
    fixture, frame, rest = ANIMATIONS[request.param]
    folder = request.getfixturevalue(fixture)
    return folder, folder / frame, folder / rest


def test_segment_onto_its_input_is_refused(animseg_executable, animation):
    folder, frame, _ = animation
    before = tree(folder)
    for target in (folder, folder / "frames", folder / "segmented", frame.parent, folder.parent):
        for given in (folder, *sorted(folder.glob("*.pvd"))):
            result = run(animseg_executable, "segment", given, "--segments", "6",
                         "--output", target)
            assert_refused(result, "cannot write series", "input")
    assert tree(folder) == before


def test_the_elephant_pvd_onto_its_folder_is_refused(animseg_executable, tmp_path):
    shared = os.environ.get("ANIMSEG_SHARED_DATA", "")
    source = pathlib.Path(shared) / "elephant-gallop"
    if not shared or not source.is_dir():
        pytest.skip("ANIMSEG_SHARED_DATA/elephant-gallop is absent")
    copy = tmp_path / "E"
    shutil.copytree(source, copy)
    before = tree(copy)
    for given in (copy, copy / "elephant-gallop.pvd"):
        result = run(animseg_executable, "segment", given, "--segments", "6", "--output", copy)
        assert_refused(result, f"cannot write series '{copy}'", "input folder")
    assert tree(copy) == before


def test_a_folder_holding_a_foreign_file_is_refused(animseg_executable, synthetic, tmp_path):
    # A folder AnimSeg did not write (no manifest) that holds a file deep down.
    foreign = tmp_path / "D"
    (foreign / "frames").mkdir(parents=True)
    (foreign / "frames" / "thesis.tex").write_text("x\n")
    before = tree(tmp_path)
    result = run(animseg_executable, "segment", synthetic, "--segments", "2", "--output", foreign)
    assert_refused(result, str(foreign / "frames" / "thesis.tex"), "no AnimSeg manifest",
                   "remove the folder or choose another")
    assert tree(tmp_path) == before

    # AnimSeg's own output with a foreign file added anywhere.
    out = tmp_path / "out"
    assert run(animseg_executable, "segment", synthetic, "--segments", "2", "--output", out,
               "--quiet").returncode == 0
    assert (out / ".animseg-manifest").read_text().startswith("# AnimSeg output manifest")
    for added in ("frames/thesis.tex", "notes.txt", "mine/deep/data.bin"):
        path = out / added
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("mine")
        before = tree(tmp_path)
        result = run(animseg_executable, "segment", synthetic, "--segments", "3", "--output", out)
        assert_refused(result, str(path), "which AnimSeg did not write")
        assert tree(tmp_path) == before
        path.unlink()
    shutil.rmtree(out / "mine")
    # Without them it is AnimSeg's again and is replaced.
    result = run(animseg_executable, "segment", synthetic, "--segments", "3", "--output", out,
                 "--quiet")
    assert result.returncode == 0, result.stderr


def test_an_old_output_without_manifest_is_refused(animseg_executable, synthetic, tmp_path):
    legacy = tmp_path / "legacy"
    assert run(animseg_executable, "segment", synthetic, "--segments", "2", "--output", legacy,
               "--quiet").returncode == 0
    (legacy / ".animseg-manifest").unlink()  # what the writer left before manifests
    before = tree(tmp_path)
    result = run(animseg_executable, "segment", synthetic, "--segments", "2", "--output", legacy)
    assert_refused(result, "no AnimSeg manifest", "remove the folder or choose another")
    assert tree(tmp_path) == before


@pytest.mark.parametrize("command", ["synth", "demo"])
def test_folder_writers_refuse_a_foreign_folder(animseg_executable, tmp_path, command):
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "keep.txt").write_text("keep")
    before = tree(tmp_path)
    arguments = (["--vertices", "800", "--poses", "2"] if command == "synth"
                 else ["--poses", "4"])
    result = run(animseg_executable, command, *arguments, "--output", folder)
    assert_refused(result, str(folder / "keep.txt"))
    assert tree(tmp_path) == before


def test_benchmark_refuses_its_input_and_a_foreign_folder(animseg_executable, synthetic,
                                                          tmp_path):
    data = synthetic.parent
    before = tree(data)
    into_input = run(animseg_executable, "benchmark", "--data", data, "--animations",
                     synthetic.name, "--no-plots", "--output", synthetic / "report")
    assert_refused(into_input, "cannot write report", "input folder")
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "keep.txt").write_text("keep")
    foreign = run(animseg_executable, "benchmark", "--data", data, "--animations",
                  synthetic.name, "--no-plots", "--output", tmp_path / "mine")
    assert_refused(foreign, "keep.txt")
    assert tree(data) == before
    assert (tmp_path / "mine" / "keep.txt").read_text() == "keep"


def test_stream_never_writes_into_its_input(animseg_executable, animation, synthetic, tmp_path):
    folder, _, _ = animation
    before = tree(folder)
    result = run(animseg_executable, "segment", folder, "--stream", "--segments", "4",
                 "--output", folder)
    assert_refused(result, "cannot write segmentation", "input folder")
    assert tree(folder) == before
    # It replaces an old series completely: only segmentation.vtp and the manifest remain.
    out = tmp_path / "out"
    assert run(animseg_executable, "segment", synthetic, "--segments", "4", "--output", out,
               "--quiet").returncode == 0
    streamed = run(animseg_executable, "segment", synthetic, "--stream", "--segments", "4",
                   "--output", out, "--quiet")
    assert streamed.returncode == 0, streamed.stderr
    assert sorted(p.name for p in out.iterdir()) == [".animseg-manifest", "segmentation.vtp"]


def single_file_commands(folder, frame, rest, elsewhere):
    """Every subcommand option that writes one file, writing `target`."""
    return {
        "rig --output": lambda t: ["rig", folder, "--bones", "4", "--output", t],
        "rig --json": lambda t: ["rig", folder, "--bones", "4", "--output", elsewhere / "r.glb",
                                 "--json", t],
        "render --output": lambda t: ["render", folder, "--segments", "4", "--output", t],
        "segment --json": lambda t: ["segment", folder, "--segments", "4", "--output",
                                     elsewhere / "seg", "--json", t],
        "evaluate --json": lambda t: ["evaluate", folder, frame, "--json", t],
        "view --screenshot": lambda t: ["view", folder, "--segments", "4", "--screenshot", t],
    }


def test_single_files_never_overwrite_an_input(animseg_executable, animation, tmp_path):
    folder, frame, rest = animation
    before = tree(folder)
    for name, arguments in single_file_commands(folder, frame, rest, tmp_path).items():
        for target in (rest, frame, folder / "report.json"):
            result = run(animseg_executable, *arguments(target))
            assert_refused(result, "cannot write", "input")
        assert tree(folder) == before, name
    assert sorted(tmp_path.iterdir()) == []


def test_single_files_replace_only_what_animseg_wrote(animseg_executable, synthetic, tmp_path):
    report = tmp_path / "report.json"
    first = run(animseg_executable, "segment", synthetic, "--segments", "4", "--output",
                tmp_path / "seg", "--json", report, "--quiet")
    assert first.returncode == 0, first.stderr
    assert json.loads(report.read_text())["generator"].startswith("AnimSeg ")
    again = run(animseg_executable, "segment", synthetic, "--segments", "5", "--output",
                tmp_path / "seg", "--json", report, "--quiet")
    assert again.returncode == 0, again.stderr
    assert json.loads(report.read_text())["reached_segments"] == 5

    image = tmp_path / "sheet.png"
    made = run(animseg_executable, "render", synthetic, "--segments", "4", "--size", "64",
               "--output", image, "--quiet")
    assert made.returncode == 0, made.stderr
    assert b"tEXtSoftware\x00AnimSeg " in image.read_bytes()
    assert run(animseg_executable, "render", synthetic, "--segments", "5", "--size", "64",
               "--output", image, "--quiet").returncode == 0

    foreign = {"notes.json": '{"mine": true}\n', "photo.png": "\x89PNG not ours",
               "model.glb": "glTF not ours"}
    for name, text in foreign.items():
        (tmp_path / name).write_text(text)
    before = tree(tmp_path)
    refusals = [
        ["segment", synthetic, "--segments", "4", "--output", tmp_path / "seg", "--json",
         tmp_path / "notes.json"],
        ["render", synthetic, "--segments", "4", "--output", tmp_path / "photo.png"],
        ["view", synthetic, "--segments", "4", "--screenshot", tmp_path / "photo.png"],
        ["rig", synthetic, "--bones", "4", "--output", tmp_path / "model.glb"],
        ["rig", synthetic, "--bones", "4", "--output", tmp_path / "new.glb", "--json",
         tmp_path / "notes.json"],
    ]
    for arguments in refusals:
        assert_refused(run(animseg_executable, *arguments), "AnimSeg did not write it")
    assert tree(tmp_path) == before


def test_every_output_is_checked_before_any_work(animseg_executable, synthetic, tmp_path):
    out = tmp_path / "out"
    for arguments in (
        ["segment", synthetic, "--segments", "4", "--output", out, "--json",
         tmp_path / "missing" / "r.json"],
        ["segment", synthetic, "--stream", "--segments", "4", "--output", out, "--json",
         tmp_path / "missing" / "r.json"],
        ["rig", synthetic, "--bones", "4", "--output", out, "--json",
         tmp_path / "missing" / "r.json"],
        ["segment", synthetic, "--segments", "4", "--output", out, "--json", out / "r.json"],
    ):
        result = run(animseg_executable, *arguments)
        assert_refused(result, "cannot write")  # one line: no stage ran before it
        assert not out.exists() and not (tmp_path / "missing").exists()
    if os.geteuid() == 0:
        return  # root writes into any folder: the unwritable case cannot be made
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o555)
    try:
        result = run(animseg_executable, "segment", synthetic, "--segments", "4", "--output",
                     out, "--json", locked / "r.json")
        assert_refused(result, "is not writable")
        assert not out.exists()
    finally:
        locked.chmod(0o755)


def test_python_write_refuses_with_the_writers_one_line(animation, tmp_path):
    import animseg
    folder, frame, _ = animation
    frames, rest = animseg.read(folder, with_rest=True)
    before = tree(folder)
    # The writer knows the poses' files: their folders and what contains them are refused.
    for target in (folder, frame.parent, frame.parent / "out", folder.parent):
        with pytest.raises(animseg.AnimSegError) as error:
            animseg.write(frames, target, rest=rest)
        message = str(error.value)
        assert message.startswith(f"cannot write series '{target}': it ")
        assert "\n" not in message and "vtkAnimSeg" not in message
    assert tree(folder) == before
    foreign = tmp_path / "foreign"
    (foreign / "frames").mkdir(parents=True)
    (foreign / "frames" / "thesis.tex").write_text("x\n")
    with pytest.raises(animseg.AnimSegError, match="thesis.tex"):
        animseg.write(frames, foreign, rest=rest)
    assert (foreign / "frames" / "thesis.tex").read_text() == "x\n"


def start_large_synth(executable, target):
    """`animseg synth` of a large animation; returns the process once its staged folder exists."""
    process = subprocess.Popen([str(executable), "synth", "--vertices", "200000", "--poses",
                                "200", "--output", str(target), "--quiet"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not any(name.startswith("." + target.name + ".tmp-")
                  for name in hidden_siblings(target)):
        assert process.poll() is None, process.stderr.read()
        assert time.monotonic() < deadline, "the write did not start"
        time.sleep(0.05)
    time.sleep(0.5)  # some frames written
    return process


@pytest.mark.parametrize("signal_number, exit_code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_an_interrupted_write_leaves_nothing_behind(animseg_executable, tmp_path, signal_number,
                                                    exit_code):
    target = tmp_path / "X"
    process = start_large_synth(animseg_executable, target)
    process.send_signal(signal_number)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == exit_code, stderr
    assert "interrupted" in stderr
    assert hidden_siblings(target) == [] and not target.exists()


def test_an_interrupted_replacement_keeps_the_earlier_output(animseg_executable, tmp_path):
    target = tmp_path / "X"
    made = run(animseg_executable, "synth", "--vertices", "800", "--poses", "2", "--output", target,
               "--quiet")
    assert made.returncode == 0, made.stderr
    before = tree(target)
    process = start_large_synth(animseg_executable, target)
    process.send_signal(signal.SIGINT)
    process.communicate(timeout=60)
    assert process.returncode == 130
    assert hidden_siblings(target) == [] and tree(target) == before


def test_a_killed_runs_leftover_is_removed_by_the_next_run(animseg_executable, tmp_path):
    target = tmp_path / "X"
    process = start_large_synth(animseg_executable, target)
    process.kill()  # SIGKILL: nothing can clean up
    process.communicate(timeout=60)
    [leftover] = hidden_siblings(target)
    assert (tmp_path / leftover / ".animseg-manifest").is_file()
    # Another target's run leaves it alone; the next run writing X removes it.
    assert run(animseg_executable, "synth", "--vertices", "800", "--poses", "2", "--output",
               tmp_path / "Y", "--quiet").returncode == 0
    assert hidden_siblings(target) == [leftover]
    again = run(animseg_executable, "synth", "--vertices", "800", "--poses", "2", "--output",
                target, "--quiet")
    assert again.returncode == 0, again.stderr
    assert hidden_siblings(target) == [] and (target / "series.pvd").is_file()
