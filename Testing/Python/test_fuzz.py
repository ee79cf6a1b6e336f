"""Malformed input files of every supported format, mutated byte by byte, truncated at every
section and given impossible header counts, through the command line and the Python API: each
must give a clean exit 2 (or a correct read), never a crash, a hang or a change to the file."""

import hashlib
import pathlib
import random
import re
import subprocess
import sys
import textwrap

import pytest

# Small enough that hundreds of runs take seconds; large enough that every section of each
# format has some bytes to mutate.
TIMEOUT = 60
MUTATIONS_PER_FILE = 24


def _synthetic_frames(count):
    import animseg

    source = animseg.vtkAnimSegSyntheticAnimationSource()
    source.SetNumberOfPoses(count)
    source.SetNumberOfParts(6)
    source.SetResolution(6)
    source.Update()
    return animseg.poses(source.GetOutputDataObject(0)), source.GetOutputDataObject(1)


def _clean_copy(pose):
    """The pose with only points and triangles (what every format stores)."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData

    copy = vtkPolyData()
    copy.SetPoints(pose.GetPoints())
    copy.SetPolys(pose.GetPolys())
    return copy


def _write_obj(pose, path):
    points = pose.GetPoints()
    lines = ["v %.9g %.9g %.9g" % points.GetPoint(i) for i in range(points.GetNumberOfPoints())]
    lines += ["f " + " ".join(str(i + 1) for i in t) for t in _triangles(pose)]
    path.write_text("\n".join(lines) + "\n")


def _triangles(pose):
    from vtkmodules.vtkCommonCore import vtkIdList

    polys, ids, result = pose.GetPolys(), vtkIdList(), []
    polys.InitTraversal()
    while polys.GetNextCell(ids):
        result.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
    return result


def _write_legacy3(pose, path):
    """A legacy VTK file in the version 3 layout ("3 a b c" cells), as older tools write it."""
    points = pose.GetPoints()
    triangles = _triangles(pose)
    lines = ["# vtk DataFile Version 3.0", "t", "ASCII", "DATASET POLYDATA",
             "POINTS %d float" % points.GetNumberOfPoints()]
    lines += ["%.9g %.9g %.9g" % points.GetPoint(i) for i in range(points.GetNumberOfPoints())]
    lines.append("POLYGONS %d %d" % (len(triangles), 4 * len(triangles)))
    lines += ["3 %d %d %d" % tuple(t) for t in triangles]
    path.write_text("\n".join(lines) + "\n")


def _writer_for(kind):
    """A function (pose, path) writing one frame file of `kind`."""
    from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
    from vtkmodules.vtkIOGeometry import vtkSTLWriter
    from vtkmodules.vtkIOPLY import vtkPLYWriter
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    def vtk_writer(factory, configure):
        def write(pose, path):
            writer = factory()
            configure(writer)
            writer.SetFileName(str(path))
            writer.SetInputData(_clean_copy(pose))
            assert writer.Write() == 1
        return write

    return {
        "obj": _write_obj,
        "vtk-legacy3": _write_legacy3,
        "ply-ascii": vtk_writer(vtkPLYWriter, lambda w: w.SetFileTypeToASCII()),
        "ply-binary": vtk_writer(vtkPLYWriter, lambda w: w.SetFileTypeToBinary()),
        "stl-ascii": vtk_writer(vtkSTLWriter, lambda w: w.SetFileTypeToASCII()),
        "stl-binary": vtk_writer(vtkSTLWriter, lambda w: w.SetFileTypeToBinary()),
        "vtk-ascii": vtk_writer(vtkPolyDataWriter, lambda w: w.SetFileTypeToASCII()),
        "vtk-binary": vtk_writer(vtkPolyDataWriter, lambda w: w.SetFileTypeToBinary()),
        "vtp-ascii": vtk_writer(vtkXMLPolyDataWriter, lambda w: w.SetDataModeToAscii()),
        "vtp-appended": vtk_writer(vtkXMLPolyDataWriter, lambda w: (
            w.SetDataModeToAppended(), w.EncodeAppendedDataOff(), w.SetCompressorTypeToNone())),
        "vtp-zlib": vtk_writer(vtkXMLPolyDataWriter, lambda w: (
            w.SetDataModeToBinary(), w.SetCompressorTypeToZLib())),
    }[kind]


KINDS = ["obj", "ply-ascii", "ply-binary", "stl-ascii", "stl-binary", "vtk-ascii", "vtk-binary",
         "vtk-legacy3", "vtp-ascii", "vtp-appended", "vtp-zlib"]


def _extension(kind):
    return "." + kind.split("-")[0]


def _truncations(data, rng):
    """Cuts at the section boundaries (each header line's end) and at spread offsets."""
    cuts = {m.end() for m in re.finditer(rb"\n", data[:4096])}
    cuts |= {rng.randrange(1, len(data)) for _ in range(MUTATIONS_PER_FILE // 2)}
    return [("truncated at %d" % cut, data[:cut]) for cut in sorted(cuts) if 0 < cut < len(data)]


def _byte_flips(data, rng):
    result = []
    for _ in range(MUTATIONS_PER_FILE):
        offset = rng.randrange(len(data))
        flipped = bytearray(data)
        flipped[offset] ^= 1 << rng.randrange(8)
        result.append(("bit flip at %d" % offset, bytes(flipped)))
    return result


def _huge_counts(data):
    """Every count a header declares, replaced by impossible values."""
    patterns = [
        rb"(element vertex )(\d+)", rb"(element face )(\d+)",
        rb"(POINTS )(\d+)", rb"(POLYGONS )(\d+)", rb"(POLYGONS \d+ )(\d+)",
        rb'(NumberOfPoints=")(\d+)', rb'(NumberOfPolys=")(\d+)',
    ]
    result = []
    for pattern in patterns:
        if re.search(pattern, data[:8192]):
            for value in (b"2000000000", b"99999999999", b"0"):
                mutated = re.sub(pattern, lambda m: m.group(1) + value, data, count=1)
                result.append(("%s -> %s" % (pattern.decode(), value.decode()), mutated))
    if len(data) > 84 and not data.startswith(b"solid"):
        for count in (0xFFFFFFFF, 1 << 30):  # binary STL: the triangle count after the header
            result.append(("STL count %d" % count,
                           data[:80] + count.to_bytes(4, "little") + data[84:]))
    return result


def _bad_indices(kind, data, vertices):
    """A face index that is negative, one past the end and far past the end."""
    result = []
    if kind == "obj":
        first_face = re.search(rb"\nf (\d+)", data)
        for value in (b"0", b"-100000", str(vertices + 1).encode(), b"100000"):
            start, end = first_face.span(1)
            result.append(("OBJ index %s" % value.decode(), data[:start] + value + data[end:]))
    elif kind == "ply-ascii":
        # The first face line follows the vertex lines.
        header_end = re.search(rb"end_header\n", data).end()
        body = data[header_end:].split(b"\n")
        face = body[vertices].split(b" ")
        for value in (b"-1", str(vertices).encode(), b"100000"):
            body_copy = list(body)
            body_copy[vertices] = b" ".join([face[0], value] + face[2:])
            result.append(("PLY index %s" % value.decode(), data[:header_end] + b"\n".join(body_copy)))
    else:
        first_index = {
            "vtk-ascii": rb"CONNECTIVITY \w+\n(\d+)",
            "vtk-legacy3": rb"POLYGONS \d+ \d+\n3 (\d+)",
            "vtp-ascii": rb'Name="connectivity"[^>]*>\s*(\d+)',
        }.get(kind)
        match = re.search(first_index, data) if first_index else None
        for value in ((b"-1", str(vertices).encode(), b"100000") if match else ()):
            start, end = match.span(1)
            result.append(("index %s" % value.decode(), data[:start] + value + data[end:]))
    return result


def _cases():
    """(kind, description, bytes) for every mutation of one valid frame of every kind."""
    frames, _ = _synthetic_frames(2)
    vertices = frames[0].GetNumberOfPoints()
    rng = random.Random(20261224)
    cases = []
    scratch = pathlib.Path(__import__("tempfile").mkdtemp())
    for kind in KINDS:
        path = scratch / ("frame" + _extension(kind))
        _writer_for(kind)(frames[1], path)
        data = path.read_bytes()
        mutations = (_truncations(data, rng) + _byte_flips(data, rng) + _huge_counts(data)
                     + _bad_indices(kind, data, vertices))
        cases += [(kind, what, mutated) for what, mutated in mutations]
    return cases


def _digest(folder):
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def fuzz_folders(tmp_path_factory):
    """One animation folder per case: a valid first frame and the mutated second frame."""
    frames, _ = _synthetic_frames(2)
    root = tmp_path_factory.mktemp("fuzz")
    folders = []
    for number, (kind, what, data) in enumerate(_cases()):
        folder = root / ("case%04d" % number)
        folder.mkdir()
        ext = _extension(kind)
        _writer_for(kind)(frames[0], folder / ("0001" + ext))
        (folder / ("0002" + ext)).write_bytes(data)
        folders.append((folder, kind, what))
    return folders


def _assert_clean_failure(result, folder, what):
    assert result.returncode >= 0, f"{what}: killed by signal {-result.returncode}"
    assert result.returncode in (0, 2), f"{what}: exit {result.returncode}: {result.stderr}"
    if result.returncode == 2:
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1, f"{what}: not one line: {result.stderr[:2000]}"
        assert lines[0].startswith("animseg: "), f"{what}: {lines[0]}"
        assert "000" in lines[0] or str(folder) in lines[0], f"{what}: names no file: {lines[0]}"


def test_cli_info_fails_cleanly_on_every_malformed_file(animseg_executable, fuzz_folders):
    counts = {0: 0, 2: 0}
    for folder, kind, what in fuzz_folders:
        before = _digest(folder)
        try:
            result = subprocess.run([str(animseg_executable), "info", str(folder), "--quiet"],
                                    capture_output=True, text=True, timeout=TIMEOUT,
                                    errors="replace")
        except subprocess.TimeoutExpired:
            pytest.fail(f"{kind}, {what}: no exit in {TIMEOUT} s")
        _assert_clean_failure(result, folder, f"{kind}, {what}")
        assert len(result.stderr) < 10000, f"{kind}, {what}: {len(result.stderr)} bytes on stderr"
        assert _digest(folder) == before, f"{kind}, {what}: the input changed"
        counts[result.returncode] += 1
    # Most mutations break the file; a few (a flipped coordinate bit) leave it valid.
    assert counts[2] > counts[0], counts


def test_cli_segment_fails_cleanly_on_malformed_files(animseg_executable, fuzz_folders,
                                                      tmp_path):
    for number, (folder, kind, what) in enumerate(fuzz_folders[::7]):
        before = _digest(folder)
        output = tmp_path / ("out%d" % number)
        result = subprocess.run([str(animseg_executable), "segment", str(folder), "--segments",
                                 "3", "--output", str(output), "--quiet"],
                                capture_output=True, text=True, timeout=TIMEOUT,
                                errors="replace")
        _assert_clean_failure(result, folder, f"{kind}, {what}")
        assert _digest(folder) == before, f"{kind}, {what}: the input changed"
        if result.returncode == 2:
            assert not output.exists(), f"{kind}, {what}: a failed run left {output}"


PYTHON_READER = textwrap.dedent("""
    import sys
    import animseg
    for folder in sys.argv[1:]:
        try:
            series = animseg.read(folder)
            fault = animseg.validate(series)
            print("read", folder, fault or "valid", flush=True)
        except animseg.AnimSegError as error:
            print("error", folder, str(error).replace("\\n", " "), flush=True)
""")


def test_python_read_raises_cleanly_on_every_malformed_file(fuzz_folders):
    folders = [str(folder) for folder, _, _ in fuzz_folders]
    result = subprocess.run([sys.executable, "-c", PYTHON_READER, *folders],
                            capture_output=True, text=True, timeout=20 * TIMEOUT,
                            errors="replace")
    assert result.returncode == 0, f"the interpreter died: {result.stderr[-3000:]}"
    lines = result.stdout.splitlines()
    assert len(lines) == len(folders)
    # VTK's own log of the failures is captured into the exceptions, not printed.
    assert result.stderr.count("ERROR") == 0, result.stderr[:3000]
    assert sum(line.startswith("error") for line in lines) > len(lines) // 2
