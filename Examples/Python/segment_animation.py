"""A Python AnimSeg pipeline: reader -> feature -> per-pose clustering -> whole segmentation.

Usage:
    python3 segment_animation.py [INPUT] [--segments N] [--output DIR] [--png FILE]

INPUT is a folder of frames or a .pvd (default: the built-in synthetic animation). With --png
the pose clusters of one pose and the final segments are rendered off-screen side by side.
"""

import argparse

import animseg
import vtk


def render_side_by_side(left, right, png, size=(1200, 500)):
    """Renders two poses, coloured by their point colours/scalars, into one PNG."""
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*size)
    for index, (pose, array) in enumerate([left, right]):
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputData(pose)
        mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray(array)
        data = pose.GetPointData().GetArray(array)
        if data.GetNumberOfComponents() == 3:
            mapper.SetColorModeToDirectScalars()
        else:
            mapper.SetScalarRange(data.GetRange())
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        renderer = vtk.vtkRenderer()
        renderer.SetViewport(index * 0.5, 0.0, index * 0.5 + 0.5, 1.0)
        renderer.SetBackground(1, 1, 1)
        renderer.AddActor(actor)
        renderer.ResetCamera()
        window.AddRenderer(renderer)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("input", nargs="?", help="folder of frames or .pvd (default: synthetic)")
    parser.add_argument("--segments", type=int, default=10)
    parser.add_argument("--output", help="write the segmented series to this folder")
    parser.add_argument("--png", help="render pose clusters and segments to this PNG")
    args = parser.parse_args()

    if args.input:
        frames, rest = animseg.read(args.input, with_rest=True)
    else:
        source = animseg.vtkAnimSegSyntheticAnimationSource()
        source.Update()
        frames, rest = source.GetOutputDataObject(0), source.GetOutputDataObject(1)

    # The per-pose stages, composed by hand: PoseClusterId on every pose.
    feature = animseg.vtkAnimSegPoseFeature()
    feature.SetInputDataObject(0, frames)
    feature.SetRestPoseData(rest)
    feature.ComputeRotationAngleOff()
    feature.ComputeRotationVectorOn()
    clustering = animseg.vtkAnimSegPoseClustering()
    clustering.SetInputConnection(feature.GetOutputPort())
    clustering.SetFeatureArrayName("RotationVector")
    clustering.SetNumberOfClusters(10)
    clustering.Update()
    clustered = clustering.GetOutputDataObject(0)
    print(f"{animseg.number_of_poses(clustered)} poses clustered into 10 connected clusters each")

    # The whole default pipeline in one call (motion merge + refinement + colours).
    result = animseg.segment(frames, rest, segments=args.segments)
    ids = animseg.poses(result)[0].GetPointData().GetArray("SegmentId")
    print(f"{int(ids.GetRange()[1]) + 1} segments")

    if args.output:
        animseg.write(result, args.output, rest=rest)
        print(f"written to {args.output}")
    if args.png:
        render_side_by_side((animseg.poses(clustered)[0], "PoseClusterId"),
                            (animseg.poses(result)[0], "SegmentColor"), args.png)
        print(f"rendered {args.png}")


if __name__ == "__main__":
    main()
