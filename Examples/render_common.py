"""What the demo's rendering scripts (render_flow.py, render_cut.py, render_layout.py,
render_rulings.py) share: a render view on white without orientation axes, and the oblique camera
that frames a whole surface.
"""
from paraview.simple import CreateView


def white_view(width, height):
    """A new render view of width x height pixels on a white background, without axes."""
    view = CreateView("RenderView")
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:  # ParaView versions without colour palettes for the background
        pass
    return view


def frame_obliquely(view, bounds):
    """Looks at the box bounds from the front, above and a little to the right, fitting it."""
    diagonal = sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)) ** 0.5
    centre = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])]
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0] + 0.4 * diagonal, centre[1] - 0.6 * diagonal, centre[2] + 1.1 * diagonal]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30.0
    view.ResetCamera()  # keep the direction, fit the whole surface
    view.GetActiveCamera().Dolly(1.25)
