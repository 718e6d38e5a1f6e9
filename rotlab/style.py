"""One meaning per colour, across the whole course.

Every figure (``rotlab.plot``), every widget and 3D scene (``rotlab.widgets``) and every
notebook that draws something itself takes its colours from here, so that a colour or a
panel position means one thing everywhere:

* the axes x, y, z are red, green and blue (lighter for a fixed reference frame), and
  always labelled with their letter;
* a rotation axis n is purple;
* the orthonormal basis r, s, t of the arbitrary-axis construction (eqs. 11-15) is
  purple (r = the axis n itself), dark yellow (s) and brown (t);
* the camera's view direction (-z of the camera, and its lens glass) is deep pink;
* the interpolation methods have one colour each, and one panel position, in
  :data:`METHOD_ORDER` (left to right): lerp orange, nlerp grey, slerp teal, Euler lerp
  maroon.

No colour means two things, and the colours that one figure tells apart by colour alone
(the four methods with the rotation axis; r, s, t; the view direction beside the camera's
x, y, z) stay apart for protanopes, deuteranopes and tritanopes (CIEDE2000 of 10 or more
in a simulation of each, Machado et al. 2009) and keep 3:1 against white:
``tests/test_colours.py`` computes it.

This module is plain data: importing it imports nothing.

>>> from rotlab import style
>>> style.AXIS_COLORS["x"], style.BASIS_COLORS["r"] == style.AXIS_COLOR
('#d62728', True)
>>> [style.METHOD_COLORS[m] for m in style.METHOD_ORDER] == list(style.METHOD_COLORS.values())
True
"""

__all__ = [
    "AXIS_COLORS",
    "LIGHT_AXIS_COLORS",
    "AXIS_COLOR",
    "BASIS_COLORS",
    "VIEW_COLOR",
    "METHOD_COLORS",
    "METHOD_LABELS",
    "METHOD_ORDER",
]

#: Colours of the x, y and z axes of a rotated (body) frame.
AXIS_COLORS = {"x": "#d62728", "y": "#2ca02c", "z": "#1f77b4"}
#: Lighter versions of :data:`AXIS_COLORS`, for reference (world) frames.
LIGHT_AXIS_COLORS = {"x": "#f4a3a3", "y": "#a6dba0", "z": "#9ecae1"}
#: Colour of a rotation axis n (and of its angle arc).
AXIS_COLOR = "#7b3294"
#: The basis r, s, t completed from the axis r = n (lecture eqs. 11-15).
BASIS_COLORS = {"r": AXIS_COLOR, "s": "#b8860b", "t": "#8e6c3a"}
#: The camera's view direction (its -z axis).
VIEW_COLOR = "#ad1457"

#: Interpolation methods, in panel order (left to right) wherever they stand side by side.
METHOD_ORDER = ("lerp", "nlerp", "slerp", "euler")
#: One colour per interpolation method.
METHOD_COLORS = {
    "lerp": "#d35400",    # matrix (or quaternion) lerp: leaves the group
    "nlerp": "#595959",   # normalised lerp: right path, wrong speed
    "slerp": "#00a3a3",   # slerp: the geodesic at constant speed (eq. 40)
    "euler": "#801500",   # lerp of Euler angles
}
#: How each method is named in titles and legends.
METHOD_LABELS = {
    "lerp": "lerp",
    "nlerp": "nlerp",
    "slerp": "slerp",
    "euler": "Euler lerp",
}
