"""Smoke test of the AnimSeg plugin in the ParaView GUI (paraview --script=THIS --exit, under
xvfb-run; see CMakeLists.txt): the GUI loads the plugin, builds the filters' property panels
from AnimSeg.xml, and runs synthetic animation -> segmentation -> series to time steps.

The GUI's exit code does not tell a failing script, so ctest looks for the line
"GUI-CHECK passed" (PASS_REGULAR_EXPRESSION). ANIMSEG_PARAVIEW_PLUGIN: the plugin's .so or a
folder searched for AnimSeg.so.
"""

import glob
import os

import paraview.simple as pv

path = os.environ.get("ANIMSEG_PARAVIEW_PLUGIN", "")
if os.path.isdir(path):
    path = sorted(glob.glob(os.path.join(path, "**", "AnimSeg.so"), recursive=True))[0]
pv.LoadPlugin(path, remote=False)

source = pv.AnimSegSyntheticAnimation(NumberOfPoses=6)
segmentation = pv.AnimSegSegmentation(Input=pv.OutputPort(source, 0),
                                      RestPose=pv.OutputPort(source, 1), NumberOfSegments=5)
pv.Show(segmentation)  # a series: shown as an outline (Representation hint)
series = pv.AnimSegSeriesToTimeSteps(Input=pv.AnimSegColorPropagation(Input=segmentation))
display = pv.Show(series)
pv.ColorBy(display, ("POINTS", "SegmentColor"))
display.MapScalars = 0
pv.Render()
segment_range = tuple(int(v) for v in series.PointData["SegmentId"].GetRange(0))
representation = pv.GetDisplayProperties(segmentation).Representation
times = len(series.TimestepValues)
print("GUI-CHECK segments %s, %d time steps, series shown as %s" % (segment_range, times, representation))
if segment_range == (0, 4) and times == 6 and representation == "Outline":
    print("GUI-CHECK passed")
