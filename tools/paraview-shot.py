"""A picture of a hempdem run with ParaView, without the GUI:

    pvbatch tools/paraview-shot.py OUTDIR FILE.png [COLOR [VIEW]]

(`xvfb-run -a pvbatch ...` on a machine without a display.) OUTDIR is a run's
output directory written with `output: {vtk: true}`; the last time of its
particles.pvd is drawn as points coloured by COLOR (a point array of the .vtp
files: fragment (default), cluster, material, radius, velocity), with the walls
as a grey wireframe, looking along VIEW (x, y (default) or z). In the ParaView
GUI the same is File > Open particles.pvd and walls.pvd."""
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, PVDReader,
                             SaveScreenshot, Show)

if len(sys.argv) < 3:
    sys.exit(__doc__)
out, png = sys.argv[1], sys.argv[2]
color = sys.argv[3] if len(sys.argv) > 3 else "fragment"
look = sys.argv[4] if len(sys.argv) > 4 else "y"
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1000, 700]
balls = PVDReader(FileName=os.path.join(out, "particles.pvd"))
shown = Show(balls, view)
shown.SetRepresentationType("Points")
shown.PointSize = 3
ColorBy(shown, ("POINTS", color))
shown.RescaleTransferFunctionToDataRange(True)
walls_pvd = os.path.join(out, "walls.pvd")
if os.path.exists(walls_pvd):
    walls = Show(PVDReader(FileName=walls_pvd), view)
    walls.SetRepresentationType("Wireframe")
    ColorBy(walls, None)
    walls.AmbientColor = walls.DiffuseColor = [0.8, 0.8, 0.8]
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = scene.EndTime
axis = {"x": [1, 0, 0], "y": [0, -1, 0], "z": [0, 0, 1]}[look]
view.CameraPosition = axis
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0] if look == "z" else [0, 0, 1]
view.ResetCamera()
SaveScreenshot(png, view)
