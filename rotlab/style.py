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
  maroon; a quaternion spline (exercise 7) is black;
* the models (:data:`MODEL_COLORS`): the airplane's nose cone dark slate, its fin yellow,
  notebook 2's marked left wing pink (:data:`MARK_COLOR`);
* guide lines (a great circle, a magnitude) black, the key times' lines light grey.

:data:`COLOR_WORDS` is the one table of what the course *says*: each thing drawn, the
colour word the prose, titles, legends and hints use for it, and its colour.
``tests/test_colours.py`` reads every markdown cell, title, legend and hint for colour
words and checks each against the thing it names there, and each word against its colour.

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
    "SPLINE_COLOR",
    "MODEL_COLORS",
    "MARK_COLOR",
    "GUIDE_COLOR",
    "KEY_LINE_COLOR",
    "COLOR_WORDS",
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
#: A quaternion spline's curve, beside the methods (exercise 7: piecewise slerp against QuaternionSpline).
SPLINE_COLOR = "#1a1a1a"

#: Face colours of the models (rotlab.shapes): the nose cone dark slate, the fin (and the camera's
#: viewfinder) yellow, so that front and top read at any rotation; the camera's lens glass the
#: colour of its view direction. No face has an axis colour, nor that of a method (the nose was
#: orange, lerp's colour).
MODEL_COLORS = {
    "fuselage": "#c9ced6",
    "nose": "#2c3e50",
    "glass": VIEW_COLOR,
    "wing": "#74879b",
    "fin": "#f1c40f",
    "tail": "#85929e",
    "camera": "#95a5a6",
    "lens": "#1b2631",      # the lens barrel: near black, unlike the grey body
}
#: Notebook 2's marked left (+y) wing: a mirror image shows at a glance (the pink wing changes sides).
#: A warm pink: the scene's bluish ground light turned the old #e377c2 a dull purple (issue 28).
MARK_COLOR = "#f0407f"
#: Guide lines drawn for reference: the great circle a tip would follow, |omega| beside its components.
GUIDE_COLOR = "#000000"
#: The vertical lines at the key times of a plot over time.
KEY_LINE_COLOR = "#bfbfbf"

#: What the course says about its colours: thing drawn -> (the colour word used for it, its colour).
#: Every colour word in a notebook's prose, a figure's title or legend, or a hint names one of these
#: things (tests/test_colours.py).
COLOR_WORDS = {
    "x axis": ("red", AXIS_COLORS["x"]),
    "y axis": ("green", AXIS_COLORS["y"]),
    "z axis": ("blue", AXIS_COLORS["z"]),
    "rotation axis": ("purple", AXIS_COLOR),
    "basis s": ("dark yellow", BASIS_COLORS["s"]),
    "basis t": ("brown", BASIS_COLORS["t"]),
    "view direction": ("deep pink", VIEW_COLOR),
    "lerp": ("orange", METHOD_COLORS["lerp"]),
    "nlerp": ("grey", METHOD_COLORS["nlerp"]),
    "slerp": ("teal", METHOD_COLORS["slerp"]),
    "Euler lerp": ("maroon", METHOD_COLORS["euler"]),
    "spline": ("black", SPLINE_COLOR),
    "nose": ("dark slate", MODEL_COLORS["nose"]),
    "fin": ("yellow", MODEL_COLORS["fin"]),
    "marked wing": ("pink", MARK_COLOR),
    "guide": ("black", GUIDE_COLOR),
    "key lines": ("grey", KEY_LINE_COLOR),
}
