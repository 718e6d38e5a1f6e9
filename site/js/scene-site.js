// The 3D scene on the course website: rotlab's scene (scene.js, the same bundle as in the
// notebooks, one copy per site) plus what a page without a kernel needs.
//
// - One-control explorers: tools/build_site.py stores in the scene's saved state a lookup
//   table, `_rotlab_table`, computed by rotlab at build time (Explorer.static_table): for
//   each setting of the swept controls, the poses and the texts. Moving the slider looks
//   the setting up and shows it; nothing is computed here. A Play control linked to the
//   slider moves it (slider = play / steps), as the kernel does in the notebook.
// - On a touch screen the foot's hint names the touch gestures.
// - The root element carries `data-static-key`, the setting shown (for the tests).
import scene from "./scene.js";

function nearest(values, v) {
  let best = 0;
  for (let i = 1; i < values.length; i++) {
    if (Math.abs(values[i] - v) < Math.abs(values[best] - v)) best = i;
  }
  return best;
}

// A touch screen (no hover, a coarse pointer): the scene's foot names the touch gestures
// (tools/build_site.py stores them as `_rotlab_touch_hint`), not the mouse's and keys'.
const TOUCH = typeof matchMedia === "function" && matchMedia("(hover: none) and (pointer: coarse)").matches;

function render({ model, el }) {
  const touchHint = model.get("_rotlab_touch_hint");
  if (TOUCH && touchHint) model.set("hint", touchHint);     // no save: there is no kernel
  const cleanup = scene.render({ model, el });
  const table = model.get("_rotlab_table");
  if (!table) return cleanup;
  const manager = model.widget_manager;
  const base = model.get("state");
  const root = el.querySelector(".rotlab-scene") || el;
  const offs = [];
  Promise.all([
    Promise.all(table.swept.map((c) => manager.get_model(c.id))),
    Promise.all(table.linked.map((c) => manager.get_model(c.id))),
    Promise.all(Object.keys(table.texts).map((id) => manager.get_model(id))),
  ]).then(([swept, linked, texts]) => {
    const textModels = Object.fromEntries(Object.keys(table.texts).map((id, i) => [id, texts[i]]));
    const baseTexts = Object.fromEntries(texts.map((m, i) => [Object.keys(table.texts)[i], m.get("value")]));
    function show() {
      const key = table.swept.map((c, i) => {
        const v = swept[i].get("value");
        return typeof v === "number" ? nearest(c.values, v) : Math.max(0, c.values.indexOf(v));
      }).join(",");
      const entry = table.entries[key];
      if (!entry) return;
      const [poses, middles] = entry;
      const state = { ...base };
      for (const [oid, pose] of Object.entries(poses)) state[oid] = { ...base[oid], ...pose };
      model.set("state", state);            // the scene redraws (no save: there is no kernel)
      for (const [id, m] of Object.entries(textModels)) {
        const [pre, suf] = table.texts[id];
        m.set("value", id in middles ? pre + middles[id] + suf : baseTexts[id]);
      }
      root.dataset.staticKey = key;
    }
    swept.forEach((m) => { m.on("change:value", show); offs.push(() => m.off("change:value", show)); });
    // the Play control drives the slider (swept[0] is the slider)
    linked.forEach((p, i) => {
      const follow = () => swept[0].set("value", p.get("value") / table.linked[i].steps);
      p.on("change:value", follow);
      offs.push(() => p.off("change:value", follow));
    });
    show();
  });
  return () => { offs.forEach((f) => f()); if (cleanup) cleanup(); };
}

export default { render };
