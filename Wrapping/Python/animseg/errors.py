"""Running a pipeline with its failure raised as one AnimSegError instead of VTK's log output."""

import warnings

from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow, vtkStringOutputWindow


class AnimSegError(RuntimeError):
    """A stage failed; the message names the stage and gives its own error in one line."""


def require_series(series, what="series"):
    """Raises TypeError unless `series` is a VTK composite data set (a pose series)."""
    if series is None or not hasattr(series, "IsA") or not series.IsA("vtkDataObjectTree"):
        raise TypeError(f"{what} must be a vtkMultiBlockDataSet (or another vtkDataObjectTree) "
                        f"of vtkPolyData poses, got {type(series).__name__}")


def require_pose(pose, what="rest"):
    """Raises TypeError unless `pose` is None or a vtkPolyData."""
    if pose is not None and (not hasattr(pose, "IsA") or not pose.IsA("vtkPolyData")):
        raise TypeError(f"{what} must be a vtkPolyData, got {type(pose).__name__}")


def _upstream(algorithm):
    """`algorithm` and every algorithm that feeds it, each once."""
    found, pending = [], [algorithm]
    while pending:
        current = pending.pop()
        if any(current is seen for seen in found):
            continue
        found.append(current)
        for port in range(current.GetNumberOfInputPorts()):
            for index in range(current.GetNumberOfInputConnections(port)):
                pending.append(current.GetInputConnection(port, index).GetProducer())
    return found


def _clean(text):
    """VTK's "ERROR: In file, line N\\nvtkClass (0x..): message\\n\\n" -> "message"."""
    text = str(text)
    marker = text.find("): ")
    if marker >= 0:
        text = text[marker + 3:]
    return " ".join(text.split())


def _is_executive_echo(message):
    # The executive repeats every algorithm failure with a dump of the request.
    return "returned failure for request" in message


def run_stage(algorithm, what=None):
    """Updates `algorithm` (a writer writes), raising AnimSegError with the first error of any
    stage of its pipeline, after "what: " when `what` is given. VTK's own error output during
    the run is captured, not printed."""
    messages = []

    def on_error(caller, event, calldata=None):
        messages.append(_clean(calldata) if calldata is not None else "failed")

    on_error.CallDataType = "string0"
    observed = []
    for stage in _upstream(algorithm):
        for subject in (stage, stage.GetExecutive()):
            observed.append((subject, subject.AddObserver("ErrorEvent", on_error)))
    previous_window = vtkOutputWindow.GetInstance()
    log = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(log)
    previous_verbosity = vtkLogger.GetCurrentVerbosityCutoff()
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    try:
        write = getattr(algorithm, "Write", None)
        succeeded = write() if write is not None else algorithm.GetExecutive().Update()
    finally:
        vtkLogger.SetStderrVerbosity(previous_verbosity)
        vtkOutputWindow.SetInstance(previous_window)
        for subject, tag in observed:
            subject.RemoveObserver(tag)
    errors = [m for m in messages if not _is_executive_echo(m)]
    for entry in log.GetOutput().split("\n\n"):
        if entry.lstrip().startswith("ERROR"):
            if not _is_executive_echo(entry):
                errors.append(_clean(entry))
        elif "Warning" in entry:
            prefix = f"{what}: " if what else ""
            warnings.warn(prefix + _clean(entry), RuntimeWarning, stacklevel=3)
    if errors or not succeeded:
        message = errors[0] if errors else "failed"
        raise AnimSegError(f"{what}: {message}" if what else message)
