"""AnimSeg: multi-resolution segmentation of mesh animations into near-rigid parts.

Every ``vtkAnimSeg*`` class of the C++ library is available here, together with small helpers
that take and return the VTK objects themselves:

>>> import animseg
>>> frames, rest = animseg.read("horse-gallop", with_rest=True)
>>> animseg.write(frames, "out")
>>> animseg.rig(frames, bones=10, rest=rest, output="rig.glb").GetERMS()

An animation is a ``vtkMultiBlockDataSet`` whose leaves, in order, are ``vtkPolyData`` poses of
one triangle mesh; the rest pose travels separately (port 1 of the readers and of the stages).
"""

from animseg.AnimSegCore import *  # noqa: F401,F403
from animseg.AnimSegIO import *  # noqa: F401,F403
from animseg.AnimSegIOGLTF import *  # noqa: F401,F403
from animseg.AnimSegRendering import *  # noqa: F401,F403
from animseg.AnimSegSegmentation import *  # noqa: F401,F403

from animseg.errors import AnimSegError  # noqa: F401
from animseg.series import (  # noqa: F401
    get_number_of_threads,
    number_of_poses,
    poses,
    read,
    set_number_of_threads,
    validate,
    write,
)
from animseg.parallel import mpi_controller  # noqa: F401
from animseg.pipeline import segment, segment_streamed  # noqa: F401
from animseg.rig import rig  # noqa: F401
from animseg.viewer import view  # noqa: F401

__version__ = "0.1.0"
