"""One meaning per colour, across the whole course.

Every figure (``rotlab.plot``), every widget and 3D scene (``rotlab.widgets``) and every
notebook that draws something itself takes its colours from here, so that a colour or a
panel position means one thing everywhere:

* the axes x, y, z are red, green and blue (lighter for a fixed reference frame);
* a rotation axis n is purple;
* the orthonormal basis r, s, t of the arbitrary-axis construction (eqs. 11-15) is
  purple (r = the axis n itself), orange (s) and brown (t);
* the camera's view direction (-z of the camera) is orange-red;
* the interpolation methods have one colour each, and one panel position, in
  :data:`METHOD_ORDER` (left to right).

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
BASIS_COLORS = {"r": AXIS_COLOR, "s": "#e67e22", "t": "#8e6c3a"}
#: The camera's view direction (its -z axis).
VIEW_COLOR = "#ff7f0e"

#: Interpolation methods, in panel order (left to right) wherever they stand side by side.
METHOD_ORDER = ("lerp", "nlerp", "slerp", "euler")
#: One colour per interpolation method.
METHOD_COLORS = {
    "lerp": "#d35400",    # matrix (or quaternion) lerp: leaves the group
    "nlerp": "#7f8c8d",   # normalised lerp: right path, wrong speed
    "slerp": AXIS_COLOR,  # slerp: the geodesic at constant speed (eq. 40)
    "euler": "#16a085",   # lerp of Euler angles
}
#: How each method is named in titles and legends.
METHOD_LABELS = {
    "lerp": "lerp",
    "nlerp": "nlerp",
    "slerp": "slerp",
    "euler": "Euler lerp",
}
