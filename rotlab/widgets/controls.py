"""Browser-side helpers of the explorers' controls: a Play control and names for sliders.

:class:`Player` stands where ``ipywidgets.Play`` stood, with the same traits (``value``,
``min``, ``max``, ``step``, ``interval``, ``playing``, ``repeat``), so that an explorer links
it to its t slider the same way; ``ipywidgets.Play`` draws three icon-only buttons with no
text, title or accessible name (a screen reader says "button" three times), these have
text ("▶ Play", "■ Stop", "Loop"), a title each, and Loop tells whether it is on
(``aria-pressed``). The browser steps ``value`` every ``interval`` ms while ``playing``, as
``ipywidgets.Play`` does; the kernel does the rest.

:class:`ControlNames` draws nothing: placed in an explorer's box, it gives each slider
handle there (ipywidgets 8 draws it as ``role="slider"`` with no accessible name: axe-core's
"ARIA input fields must have an accessible name", serious) the slider's own label as its
``aria-label``, and keeps doing so as the sliders are drawn again; and it gives each of
its ToggleButtons (the x/y/z axis choice) ``aria-pressed``, kept in step with the choice
(ipywidgets marks the chosen button by a CSS class only, which is not announced).

This module imports anywidget and traitlets only.

>>> from rotlab.widgets.controls import Player
>>> p = Player(value=5, max=10)
>>> p.value = 99; p.value            # clamped to [min, max], as ipywidgets.Play does
10
"""

from __future__ import annotations

import anywidget
import traitlets as T

__all__ = ["Player", "ControlNames"]

_ESM = r"""
function render({ model, el }) {
  const box = document.createElement("div");
  box.className = "rotlab-player";
  box.setAttribute("role", "group");
  const button = (cls, glyph, text, title) => {
    const b = document.createElement("button");
    b.type = "button";
    b.className = `jupyter-button rp-${cls}`;
    b.title = title;
    const g = document.createElement("span");
    g.setAttribute("aria-hidden", "true");
    g.textContent = glyph;
    const t = document.createElement("span");
    t.textContent = text;
    b.append(g, t);
    box.appendChild(b);
    return [b, g, t];
  };
  const [play, playGlyph, playText] = button("play", "\u25b6", "Play",
    "play: t runs up to 1 (again: pause)");
  const [stop] = button("stop", "\u25a0", "Stop", "stop, and back to the start (t = 0)");
  const [loop] = button("loop", "\u21bb", "Loop", "loop: start again at the end");
  el.appendChild(box);

  let timer = 0;
  function tick() {
    let v = model.get("value") + model.get("step");
    if (v > model.get("max")) {
      if (!model.get("repeat")) { model.set("playing", false); model.save_changes(); return; }
      v = model.get("min");
    }
    model.set("value", v);
    model.save_changes();
  }
  function sync() {
    const on = model.get("playing");
    playGlyph.textContent = on ? "\u275a\u275a" : "\u25b6";
    playText.textContent = on ? "Pause" : "Play";
    clearInterval(timer);
    timer = on ? setInterval(tick, Math.max(10, model.get("interval"))) : 0;
    loop.setAttribute("aria-pressed", model.get("repeat") ? "true" : "false");
    loop.classList.toggle("mod-active", !!model.get("repeat"));
    box.setAttribute("aria-label", model.get("description") || "animation");
  }
  play.addEventListener("click", () => {
    const on = !model.get("playing");
    if (on && model.get("value") >= model.get("max")) model.set("value", model.get("min"));
    model.set("playing", on);
    model.save_changes();
  });
  stop.addEventListener("click", () => {
    model.set("playing", false);
    model.set("value", model.get("min"));
    model.save_changes();
  });
  loop.addEventListener("click", () => {
    model.set("repeat", !model.get("repeat"));
    model.save_changes();
  });
  for (const n of ["playing", "repeat", "interval", "description"]) model.on(`change:${n}`, sync);
  sync();
  return () => clearInterval(timer);
}
export default { render };
"""

_CSS = """
.rotlab-player { display: flex; flex-wrap: wrap; gap: 4px; align-items: center; }
.rotlab-player button.jupyter-button { width: auto; padding: 0 10px; gap: 5px;
  display: inline-flex; align-items: center; }
.rotlab-player button.jupyter-button:focus-visible { outline: 2px solid #1a5fb4;
  outline-offset: 1px; }
"""


class Player(anywidget.AnyWidget):
    """Play / Pause, Stop and Loop for an integer ``value`` from ``min`` to ``max``.

    Attributes (synced traits)
    --------------------------
    value, min, max, step : int
    interval : int
        Milliseconds between two steps while playing.
    playing, repeat : bool
    description : str
        The group's accessible name ("play t").
    """

    _esm = _ESM
    _css = _CSS
    value = T.Int(0).tag(sync=True)
    min = T.Int(0).tag(sync=True)
    max = T.Int(100).tag(sync=True)
    step = T.Int(1).tag(sync=True)
    interval = T.Int(100).tag(sync=True)
    playing = T.Bool(False).tag(sync=True)
    repeat = T.Bool(False).tag(sync=True)
    description = T.Unicode("play").tag(sync=True)

    @T.validate("value")
    def _clamp(self, proposal):
        return max(self.min, min(self.max, int(proposal["value"])))

    def __repr__(self):
        return "<rotlab Player: run this cell to see it (widgets show only while the kernel runs)>"


_NAMES_ESM = r"""
// The explorer's box is the parent of this (empty) view: name its slider handles after the
// sliders' labels, now and whenever the box's content changes.
function render({ el }) {
  el.style.display = "none";
  let box = null, observer = null, queued = false;
  function name() {
    queued = false;
    if (!box) return;
    for (const s of box.querySelectorAll(".widget-slider")) {
      const label = s.querySelector(".widget-label");
      const text = label ? (label.textContent || "").trim() : "";
      for (const h of s.querySelectorAll(".noUi-handle, [role='slider']"))
        if (text && h.getAttribute("aria-label") !== text) h.setAttribute("aria-label", text);
    }
    // ToggleButtons (the x/y/z axis choice): ipywidgets marks the chosen one by a class only,
    // which a screen reader does not announce; aria-pressed says which is on.
    for (const b of box.querySelectorAll(".widget-toggle-buttons button.widget-toggle-button")) {
      const on = b.classList.contains("mod-active") ? "true" : "false";
      if (b.getAttribute("aria-pressed") !== on) b.setAttribute("aria-pressed", on);
    }
  }
  function attach() {
    box = el.parentElement && el.parentElement.closest(".widget-box");
    if (!box) { setTimeout(attach, 100); return; }
    name();
    observer = new MutationObserver(() => { if (!queued) { queued = true; requestAnimationFrame(name); } });
    // class changes too: a toggle button turns mod-active without any child changing
    observer.observe(box, { childList: true, subtree: true, attributes: true, attributeFilter: ["class"] });
  }
  attach();
  return () => { if (observer) observer.disconnect(); };
}
export default { render };
"""


# The explorers' narrow layout (every explorer holds a ControlNames, so anywidget puts this
# CSS on the page once): at 200% zoom with JupyterLab's file browser open the output area
# is about 130 px (500 CSS px: two 33 px side bars, the 250 px file browser, the cell's
# margins; JupyterLab puts the prompt above the output at that width). Below 360 px each
# slider, menu and button row of an explorer stacks: the label above, the slider and its
# value below, full width; nothing keeps a fixed width wider than the room.
_NAMES_CSS = """
.rotlab-explorer { container-type: inline-size; container-name: rotlab-explorer; }
@container rotlab-explorer (max-width: 360px) {
  .rotlab-explorer .widget-slider, .rotlab-explorer .widget-dropdown {
    flex-wrap: wrap; height: auto; width: calc(100% - 4px) !important;
    max-width: calc(100% - 4px) !important; }
  .rotlab-explorer .widget-slider > .widget-label,
  .rotlab-explorer .widget-dropdown > .widget-label {
    width: 100% !important; max-width: 100%; text-align: left; padding: 0 0 0 2px;
    overflow-wrap: anywhere; white-space: normal; line-height: 1.3; }
  .rotlab-explorer .widget-slider .slider-container { flex: 1 1 40px; min-width: 40px;
    margin-left: 10px; }
  .rotlab-explorer .widget-slider .widget-readout { flex: 0 1 auto; min-width: 0; }
  .rotlab-explorer .widget-dropdown > select { flex: 1 1 auto; min-width: 0; width: 100%; }
  .rotlab-explorer .widget-hbox, .rotlab-explorer .widget-html, .rotlab-explorer .widget-html-content {
    max-width: 100% !important; min-width: 0; }
  .rotlab-explorer .widget-html-content { white-space: normal; overflow-wrap: anywhere; }
  .rotlab-explorer .widget-toggle-buttons .widget-toggle-button { width: auto; min-width: 0; }
  .rotlab-explorer .widget-toggle-buttons { flex-wrap: wrap; height: auto; }
  .rotlab-explorer .widget-toggle-buttons > div { flex-wrap: wrap; }
}
"""


class ControlNames(anywidget.AnyWidget):
    """Names the slider handles of the box it is placed in after their labels (see above);
    carries the explorers' narrow layout (``_NAMES_CSS``)."""

    _esm = _NAMES_ESM
    _css = _NAMES_CSS

    def __repr__(self):
        return "<rotlab ControlNames>"
