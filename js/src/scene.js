// The 3D scene of rotlab's widgets: an anywidget front end drawn with three.js.
//
// Python (rotlab.scene.Scene) owns the maths. It sends, once, the list of objects
// (`objects`: kind, panel, static parameters such as colours and meshes) and, on every
// update, their poses (`state`: object id -> 3x3 matrices, arrow ends, path points,
// texts, visibility). This file only draws them and reports what the mouse did:
//
// - orbit / zoom (OrbitControls) changes the view only, never a pose;
// - an arcball drag on a grabbable object sets `grab` = {id, q: [w, x, y, z], drag},
//   the world rotation from the start of drag number `drag` to now; Python turns the
//   object (and its numbers) and sends the new pose back.
//
// A press picks the nearest body under the pointer: it is grabbed if it is grabbable (a
// faint keyframe ghost among others: it turns brighter while dragged); a press anywhere
// else (or on a body that cannot be grabbed) orbits.
//
// The keyboard does all of it too (the canvas focused): arrows orbit, + / - zoom, 0 or Home
// resets the view, g turns the arrows to turning the grabbable object (g again: the next
// one, then off; Esc: off), reported as the same `grab` as a drag.
//
// For screen readers the scene has a name (`label`) and a text description of what it
// shows and of the current pose (`description`, computed by Python), read out politely.
//
// The root element has the class `rotlab-scene`, holds the WebGL canvas and carries
// `data-frames`, the number of frames drawn so far, and `data-grabbable`, the number of
// grabbable objects, `data-width` (the canvas width now) and `data-key-grab` (the object the
// keyboard turns, or "") (for the tests and the benchmark); `root.rotlabPick(clientX, clientY)`
// tells the tests which object a press at that point would grab (its id, or null);
// `root.rotlabLayout()` gives, per panel, the screen box of the drawn objects and of every
// label's card (the home view fills the panel; no two labels overlap).

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { Line2 } from "three/examples/jsm/lines/Line2.js";
import { LineGeometry } from "three/examples/jsm/lines/LineGeometry.js";
import { LineMaterial } from "three/examples/jsm/lines/LineMaterial.js";

// The scene fits its container: as wide as the output area allows, at most `width` px (the
// canvas keeps the width : height ratio of `width` x `height`, so the picture scales, down
// to 320 px and below); the hint and the buttons sit under the canvas and wrap. Every text
// is dark on white (contrast >= 4.5:1): a colour that carries meaning (a legend row, a
// panel title) is shown as a swatch or an underline beside dark text, never as text colour.
// Below this canvas width the legend stands under the canvas, not over it (issue 28).
const NARROW_PX = 520;

const CSS = `
.rotlab-scene { position: relative; display: block; box-sizing: border-box; width: 100%;
  user-select: none; background: #ffffff; border: 1px solid #d5d8dc; border-radius: 4px;
  font-family: var(--jp-ui-font-family, sans-serif); color: #222; }
.rotlab-scene .rs-view { position: relative; touch-action: none; }
.rotlab-scene canvas { display: block; max-width: 100%; outline: none; }
.rotlab-scene canvas:focus { outline: 3px solid #1a5fb4; outline-offset: -3px; }
.rotlab-scene .rs-title { position: absolute; top: 4px; font-size: 13px; font-weight: 600;
  text-align: center; pointer-events: none; color: #222; line-height: 1.45;
  padding: 0 2px; box-sizing: border-box; }
.rotlab-scene .rs-title span { background: rgba(255,255,255,0.85); padding: 0 3px;
  border-bottom: 3px solid transparent; }
.rotlab-scene .rs-legend { position: absolute; top: 24px; left: 6px; font-size: 12px;
  line-height: 1.35; pointer-events: none; }
.rotlab-scene .rs-legend span { background: rgba(255,255,255,0.85); padding: 0 3px;
  font-weight: 600; color: #222; }
.rotlab-scene .rs-legend i { display: inline-block; width: 0.8em; height: 0.8em;
  margin-right: 4px; vertical-align: -0.05em; border-radius: 2px; }
.rotlab-scene .rs-foot { display: flex; flex-wrap: wrap; align-items: center;
  gap: 3px 8px; padding: 3px 4px 3px 8px; border-top: 1px solid #e3e5e8; }
.rotlab-scene .rs-hint { flex: 1 1 14em; min-width: 0; font-size: 11px; color: #555;
  overflow-wrap: anywhere; }
.rotlab-scene .rs-mode { font-size: 11px; font-weight: 600; color: #ffffff;
  background: #1a5fb4; border-radius: 3px; padding: 1px 5px; }
.rotlab-scene .rs-mode:empty { display: none; }
.rotlab-scene .rs-bar { display: flex; flex-wrap: wrap; gap: 4px; margin-left: auto; }
.rotlab-scene .rs-bar button { font-size: 11px; padding: 1px 6px; cursor: pointer;
  background: #ffffff; color: #222; border: 1px solid #767680; border-radius: 3px; }
.rotlab-scene .rs-bar button:focus-visible { outline: 2px solid #1a5fb4; outline-offset: 1px; }
/* Narrow (sizeCanvas sets rs-narrow below NARROW_PX: 320 px, or 200% zoom with the file browser
   open): the legend over the canvas covered more than half of it, and the hint below; it moves
   under the canvas, its rows side by side. */
.rotlab-scene.rs-narrow .rs-legend { position: static; display: flex; flex-wrap: wrap;
  gap: 0 10px; padding: 3px 6px 0; font-size: 11px; }
.rotlab-scene .rs-sr { position: absolute; width: 1px; height: 1px; padding: 0; margin: -1px;
  overflow: hidden; clip: rect(0 0 0 0); clip-path: inset(50%); white-space: nowrap;
  border: 0; }
`;
let sceneCount = 0;

function injectCss() {
  if (document.getElementById("rotlab-scene-css")) return;
  const style = document.createElement("style");
  style.id = "rotlab-scene-css";
  style.textContent = CSS;
  document.head.appendChild(style);
}

const Y_AXIS = new THREE.Vector3(0, 1, 0);

// Software WebGL (SwiftShader: headless Chromium, machines without a GPU) pays for every
// multisampled pixel on the CPU: draw without MSAA there, with it on a real GPU.
let softwareGL = null;
function isSoftwareGL() {
  if (softwareGL !== null) return softwareGL;
  softwareGL = false;
  try {
    const gl = document.createElement("canvas").getContext("webgl2");
    const ext = gl && gl.getExtension("WEBGL_debug_renderer_info");
    const name = ext ? String(gl.getParameter(ext.UNMASKED_RENDERER_WEBGL)) : "";
    softwareGL = /swiftshader|llvmpipe|software/i.test(name);
    const lose = gl && gl.getExtension("WEBGL_lose_context");
    if (lose) lose.loseContext();
  } catch (e) { /* keep the default */ }
  return softwareGL;
}

// A 3x3 matrix (row-major, 9 numbers) and a scale -> Matrix4.
function matrix4(m, scale = 1, origin = null) {
  const M = new THREE.Matrix4();
  const s = scale;
  const o = origin || [0, 0, 0];
  M.set(m[0] * s, m[1] * s, m[2] * s, o[0],
        m[3] * s, m[4] * s, m[5] * s, o[1],
        m[6] * s, m[7] * s, m[8] * s, o[2],
        0, 0, 0, 1);
  return M;
}

// ---------------------------------------------------------------- primitives
class Arrow {
  constructor(color, radius, head, opacity) {
    const mat = new THREE.MeshLambertMaterial({ color, transparent: opacity < 1, opacity });
    this.group = new THREE.Group();
    this.radius = radius;
    this.head = head;
    this.shaft = new THREE.Mesh(Arrow.cyl, mat);
    this.tip = new THREE.Mesh(Arrow.cone, mat);
    this.group.add(this.shaft, this.tip);
  }
  set(a, b) {
    const A = new THREE.Vector3(...a), B = new THREE.Vector3(...b);
    const d = B.clone().sub(A);
    const len = d.length();
    if (len < 1e-9) { this.group.visible = false; return; }
    this.group.visible = true;
    d.divideScalar(len);
    const head = Math.min(this.head, 0.6 * len);
    const q = new THREE.Quaternion().setFromUnitVectors(Y_AXIS, d);
    const shaftLen = Math.max(len - head, 1e-6);
    this.shaft.position.copy(A).addScaledVector(d, shaftLen / 2);
    this.shaft.quaternion.copy(q);
    this.shaft.scale.set(this.radius, shaftLen, this.radius);
    this.tip.position.copy(A).addScaledVector(d, len - head / 2);
    this.tip.quaternion.copy(q);
    this.tip.scale.set(this.radius * 2.6, head, this.radius * 2.6);
  }
}
Arrow.cyl = new THREE.CylinderGeometry(1, 1, 1, 10, 1);
Arrow.cone = new THREE.ConeGeometry(1, 1, 14, 1);

function labelSprite(text, color, size) {
  const canvas = document.createElement("canvas");
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ depthTest: false,
    transparent: true }));
  sprite.renderOrder = 10;
  const obj = { sprite, canvas, text: null, size, color };
  sprite.userData.text = () => obj.text;
  obj.setText = (t) => {
    if (t === obj.text) return;
    obj.text = t;
    const px = 64;
    const ctx = canvas.getContext("2d");
    ctx.font = `bold ${px}px sans-serif`;
    const w = Math.max(1, Math.ceil(ctx.measureText(t).width)) + 28;
    canvas.width = w;
    canvas.height = px + 16;
    ctx.font = `bold ${px}px sans-serif`;
    ctx.textBaseline = "middle";
    ctx.textAlign = "center";
    // drawn on top of everything (depthTest off): a white card behind the letters keeps
    // a label readable where it crosses an arrow, a ring or a body of the same hue
    if (t) {
      ctx.fillStyle = "rgba(255,255,255,0.82)";
      const r = 14;
      ctx.beginPath();
      ctx.moveTo(r, 0); ctx.lineTo(w - r, 0); ctx.quadraticCurveTo(w, 0, w, r);
      ctx.lineTo(w, canvas.height - r); ctx.quadraticCurveTo(w, canvas.height, w - r, canvas.height);
      ctx.lineTo(r, canvas.height); ctx.quadraticCurveTo(0, canvas.height, 0, canvas.height - r);
      ctx.lineTo(0, r); ctx.quadraticCurveTo(0, 0, r, 0);
      ctx.fill();
    }
    ctx.lineWidth = 10;
    ctx.strokeStyle = "rgba(255,255,255,0.95)";
    ctx.strokeText(t, w / 2, canvas.height / 2);
    ctx.fillStyle = obj.color;
    ctx.fillText(t, w / 2, canvas.height / 2);
    if (sprite.material.map) sprite.material.map.dispose();
    const tex = new THREE.CanvasTexture(canvas);
    tex.colorSpace = THREE.SRGBColorSpace;
    sprite.material.map = tex;
    sprite.material.needsUpdate = true;
    sprite.scale.set(size * w / canvas.height, size, 1);
  };
  return obj;
}

function fatLine(color, width, opacity, dashed) {
  const mat = new LineMaterial({ color, linewidth: width, transparent: opacity < 1, opacity,
    dashed: !!dashed, dashSize: 0.06, gapSize: 0.04, worldUnits: false });
  const line = new Line2(new LineGeometry(), mat);
  return line;
}

// ---------------------------------------------------------------- object kinds
// Each builder returns {node, set(state), pick?} where node is added to its panel's scene.
const KINDS = {
  body(p) {
    // p.vertices: flat [x,y,z,...] triangles (3 vertices each); p.colors: one "#rrggbb"
    // per triangle; p.edges: optional line segments [x,y,z, x,y,z, ...] (camera frustum).
    const pos = new Float32Array(p.vertices);
    const col = new Float32Array(pos.length);
    const c = new THREE.Color();
    for (let t = 0; t < pos.length / 9; t++) {
      c.set(p.colors[t]);   // sRGB in, linear working colour out (ColorManagement)
      for (let k = 0; k < 3; k++) col.set([c.r, c.g, c.b], 9 * t + 3 * k);
    }
    const geom = new THREE.BufferGeometry();
    geom.setAttribute("position", new THREE.BufferAttribute(pos, 3));
    geom.setAttribute("color", new THREE.BufferAttribute(col, 3));
    geom.computeVertexNormals();
    const opacity = p.opacity ?? 1;
    const mat = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide,
      transparent: opacity < 1, opacity, depthWrite: opacity >= 1 });
    const mesh = new THREE.Mesh(geom, mat);
    const node = new THREE.Group();
    node.matrixAutoUpdate = false;
    node.add(mesh);
    if (opacity >= 1) {
      const edges = new THREE.LineSegments(new THREE.EdgesGeometry(geom, 20),
        new THREE.LineBasicMaterial({ color: 0x333333, transparent: true, opacity: 0.5 }));
      node.add(edges);
    }
    if (p.edges && p.edges.length) {
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(p.edges), 3));
      node.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({
        color: p.edge_color || "#555555", transparent: true, opacity: 0.8 })));
    }
    const scale = p.scale ?? 1;
    return {
      node, pick: mesh,
      set(s) {
        if (s.m) { node.matrix.copy(matrix4(s.m, scale, s.o)); node.matrixWorldNeedsUpdate = true; }
      },
    };
  },
  frame(p) {
    const node = new THREE.Group();
    const arrows = [], labels = [];
    for (let i = 0; i < 3; i++) {
      const a = new Arrow(p.colors[i], p.radius ?? 0.018, p.head ?? 0.1, p.opacity ?? 1);
      arrows.push(a);
      node.add(a.group);
      if (p.labels) {
        const l = labelSprite(p.labels[i], p.colors[i], p.label_size ?? 0.16);
        l.setText(p.labels[i]);
        l.sprite.userData.axisLabel = true;
        l.sprite.userData.label = true;
        l.sprite.userData.base = new THREE.Vector2(0.5, 0.5);
        labels.push(l);
        node.add(l.sprite);
      }
    }
    const len = p.length ?? 1;
    return {
      node,
      set(s) {
        if (!s.m) return;
        const o = s.o || [0, 0, 0];
        for (let i = 0; i < 3; i++) {
          const d = [s.m[i], s.m[3 + i], s.m[6 + i]];   // column i
          const b = [o[0] + len * d[0], o[1] + len * d[1], o[2] + len * d[2]];
          arrows[i].set(o, b);
          if (labels[i]) {
            const f = 1 + 0.14 / Math.max(Math.hypot(...d) * len, 1e-6);
            labels[i].sprite.position.set(o[0] + f * len * d[0], o[1] + f * len * d[1],
                                          o[2] + f * len * d[2]);
          }
        }
      },
    };
  },
  arrow(p) {
    const a = new Arrow(p.color, p.radius ?? 0.018, p.head ?? 0.1, p.opacity ?? 1);
    return { node: a.group, set(s) { if (s.a && s.b) a.set(s.a, s.b); } };
  },
  line(p) {
    const line = fatLine(p.color, p.width ?? 2, p.opacity ?? 1, p.dashed);
    return {
      node: line,
      set(s) {
        if (!s.pts) return;
        const flat = s.pts.flat();
        if (flat.length < 6) { line.visible = false; return; }
        line.geometry.dispose();
        line.geometry = new LineGeometry();
        line.geometry.setPositions(flat);
        if (p.dashed) line.computeLineDistances();
      },
    };
  },
  points(p) {
    const node = new THREE.Group();
    const mat = new THREE.MeshLambertMaterial({ color: p.color });
    const geo = new THREE.SphereGeometry(p.size ?? 0.04, 12, 8);
    return {
      node,
      set(s) {
        if (!s.pts) return;
        while (node.children.length < s.pts.length) node.add(new THREE.Mesh(geo, mat));
        node.children.forEach((m, i) => {
          m.visible = i < s.pts.length;
          if (m.visible) m.position.set(...s.pts[i]);
        });
      },
    };
  },
  sphere(p) {
    const node = new THREE.Group();
    const r = p.radius ?? 1;
    node.add(new THREE.Mesh(new THREE.SphereGeometry(r, 32, 16),
      new THREE.MeshLambertMaterial({ color: "#dfe6ee", transparent: true, opacity: 0.22,
        depthWrite: false })));
    const pts = [];
    const nm = p.meridians ?? 12, np_ = p.parallels ?? 7;
    for (let i = 0; i < nm; i++) {
      const ph = (Math.PI * i) / nm;
      for (let k = 0; k < 64; k++) {
        const t0 = (2 * Math.PI * k) / 64, t1 = (2 * Math.PI * (k + 1)) / 64;
        for (const t of [t0, t1])
          pts.push(r * Math.cos(ph) * Math.cos(t), r * Math.sin(ph) * Math.cos(t), r * Math.sin(t));
      }
    }
    for (let j = 1; j < np_; j++) {
      const el = -Math.PI / 2 + (Math.PI * j) / np_;
      for (let k = 0; k < 64; k++) {
        const t0 = (2 * Math.PI * k) / 64, t1 = (2 * Math.PI * (k + 1)) / 64;
        for (const t of [t0, t1])
          pts.push(r * Math.cos(el) * Math.cos(t), r * Math.cos(el) * Math.sin(t), r * Math.sin(el));
      }
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(pts), 3));
    node.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: "#8c96a0",
      transparent: true, opacity: 0.45 })));
    return { node, set() {} };
  },
  ring(p) {
    // a gimbal ring: a torus of radius p.radius in the local xy plane; it turns about its
    // local x axis, drawn as two axle stubs from the ring out to p.axle (its pivots).
    const node = new THREE.Group();
    node.matrixAutoUpdate = false;
    const mat = new THREE.MeshLambertMaterial({ color: p.color });
    node.add(new THREE.Mesh(new THREE.TorusGeometry(p.radius, p.tube ?? 0.03, 10, 72), mat));
    const len = Math.max((p.axle ?? p.radius + 0.1) - p.radius, 0.02);
    for (const sgn of [1, -1]) {
      const stub = new THREE.Mesh(Arrow.cyl, mat);
      stub.scale.set(0.018, len, 0.018);
      stub.rotation.z = -Math.PI / 2;
      stub.position.set(sgn * (p.radius + len / 2), 0, 0);
      node.add(stub);
      const knob = new THREE.Mesh(new THREE.SphereGeometry(0.035, 10, 8), mat);
      knob.position.set(sgn * p.radius, 0, 0);
      node.add(knob);
    }
    return {
      node,
      set(s) {
        if (s.m) { node.matrix.copy(matrix4(s.m)); node.matrixWorldNeedsUpdate = true; }
        if (s.color) mat.color.set(s.color);
      },
    };
  },
  text(p) {
    const l = labelSprite(p.text || "", p.color, p.size ?? 0.16);
    // anchor "left": the label starts at its point and runs to the right (beside an
    // arrow's tip, not on top of the arrow); default: centred on its point
    // anchor "away": beside its point, on the side away from the direction `d` as seen on
    // the screen (the label of an arrow's tip sits past the tip, never over the arrow)
    if (p.anchor === "left") l.sprite.center.set(-0.08, 0.5);
    if (p.anchor === "away") l.sprite.userData.away = new THREE.Vector3(0, 0, 1);
    l.sprite.userData.label = true;
    l.sprite.userData.base = l.sprite.center.clone();
    l.setText(p.text || "");
    return {
      node: l.sprite,
      set(s) {
        if (s.p) l.sprite.position.set(...s.p);
        if (s.d && l.sprite.userData.away) l.sprite.userData.away.set(...s.d);
        if (s.text !== undefined) l.setText(s.text);
      },
    };
  },
};

// ---------------------------------------------------------------- the widget
function render({ model, el }) {
  injectCss();
  const root = document.createElement("div");
  root.className = "rotlab-scene";
  root.setAttribute("data-frames", "0");
  root.setAttribute("role", "group");
  el.appendChild(root);
  const uid = `rotlab-scene-${++sceneCount}`;
  const view = document.createElement("div");
  view.className = "rs-view";
  root.appendChild(view);

  const soft = isSoftwareGL();
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: !soft, preserveDrawingBuffer: true });
  } catch (err) {
    // no WebGL here (disabled, no driver): say so, and how to get the same picture without it
    root.setAttribute("data-webgl", "0");
    const note = document.createElement("p");
    note.className = "rs-no-webgl";
    note.setAttribute("role", "status");
    note.style.cssText = "margin:0;padding:10px 12px;border-left:4px solid #c62828;border-radius:4px;"
      + "background:#fff8f7;color:#222;font-size:13px;line-height:1.45";
    note.textContent = "This 3D view needs WebGL, which this browser does not offer here. "
      + "Run the cell again with renderer=\"matplotlib\" added to the explorer's call "
      + "(for example widgets.euler_explorer(renderer=\"matplotlib\")): "
      + "the same picture, drawn in the kernel as an image that the sliders turn.";
    root.appendChild(note);
    return () => {};
  }
  root.setAttribute("data-software-gl", soft ? "1" : "0");
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.setScissorTest(true);
  renderer.setClearColor(0xffffff, 1);
  const canvas = renderer.domElement;
  // keyboard: the canvas takes focus (a ring shows it) and its keys are its own: JupyterLab
  // and Notebook 7 leave keys alone in an element marked data-lm-suppress-shortcuts; a
  // screen reader passes them through to an element of role "application"
  canvas.tabIndex = 0;
  canvas.setAttribute("role", "application");
  canvas.setAttribute("aria-roledescription", "3D scene");
  canvas.setAttribute("data-lm-suppress-shortcuts", "true");
  canvas.setAttribute("aria-describedby", `${uid}-desc ${uid}-hint`);
  view.appendChild(canvas);

  const camera = new THREE.PerspectiveCamera(32, 1, 0.05, 100);
  // under the canvas: the hint (it names the keys), the keyboard grab mode, the buttons
  const foot = document.createElement("div");
  foot.className = "rs-foot";
  root.appendChild(foot);
  const hint = document.createElement("div");
  hint.className = "rs-hint";
  hint.id = `${uid}-hint`;
  foot.appendChild(hint);
  const mode = document.createElement("div");
  mode.className = "rs-mode";
  mode.setAttribute("role", "status");
  foot.appendChild(mode);
  const bar = document.createElement("div");
  bar.className = "rs-bar";
  foot.appendChild(bar);
  // what the scene shows and the current pose, in words (computed by Python: `description`),
  // read out politely by a screen reader when it changes (at most one change per 0.6 s)
  const desc = document.createElement("div");
  desc.className = "rs-sr";
  desc.id = `${uid}-desc`;
  desc.setAttribute("aria-live", "polite");
  root.appendChild(desc);
  const resetBtn = document.createElement("button");
  resetBtn.textContent = "reset view";
  resetBtn.title = "back to the default view point (key 0 or Home on the scene)";
  resetBtn.className = "rs-reset";
  bar.appendChild(resetBtn);
  const upBtn = document.createElement("button");
  upBtn.className = "rs-up";
  upBtn.title = "which world axis points up on the screen (the course uses z; cameras often y)";
  bar.appendChild(upBtn);
  const showUp = () => { upBtn.textContent = `${model.get("up")} up`; };
  upBtn.addEventListener("click", () => {
    model.set("up", model.get("up") === "y" ? "z" : "y");
    model.save_changes();
  });

  let panels = [];      // {scene, title div, legend div, bodies: [[mesh, id, grab]]}
  let objects = {};     // id -> {panel, api, json}
  let frames = 0;
  let pending = false;

  let rafId = 0;
  function draw() {
    if (pending) { cancelAnimationFrame(rafId); pending = false; }
    const t0 = performance.now();
    const w = size.w, h = size.h;
    const n = Math.max(panels.length, 1);
    const pw = w / n;
    camera.aspect = pw / h;
    camera.updateProjectionMatrix();
    for (const line of lines) line.material.resolution.set(pw, h);
    camera.updateMatrixWorld();
    for (const p of panels) declutter(p, pw, h);
    panels.forEach((p, i) => {
      renderer.setViewport(i * pw, 0, pw, h);
      renderer.setScissor(i * pw, 0, pw, h);
      renderer.render(p.scene, camera);
    });
    frames += 1;
    root.setAttribute("data-draw-ms", (performance.now() - t0).toFixed(1));
    root.setAttribute("data-frames", String(frames));
  }
  function requestDraw() {          // orbiting: at most one frame per display refresh
    if (pending) return;
    pending = true;
    rafId = requestAnimationFrame(() => { pending = false; draw(); });
  }

  // a label with anchor "away": its card starts at its point and extends along the screen
  // direction of `away` (right of an arrow pointing right or up, left of one pointing left)
  const _pa = new THREE.Vector3(), _pb = new THREE.Vector3();
  function placeAway(sp) {
    _pa.copy(sp.position).project(camera);
    _pb.copy(sp.position).add(sp.userData.away).project(camera);
    const dx = (_pb.x - _pa.x) * camera.aspect, dy = _pb.y - _pa.y;
    const len = Math.hypot(dx, dy);
    if (len < 1e-3 || Math.abs(dx) < 0.35 * len) sp.center.set(-0.08, 0.5);  // up/down: right
    else if (dx > 0) sp.center.set(-0.08, 0.5 + 0.5 * dy / len);
    else sp.center.set(1.08, 0.5 + 0.5 * dy / len);
  }

  // No two labels of a panel overlap: each label (in the order the objects were added)
  // takes the first place beside its point whose card meets no card already placed and
  // stays inside the panel: its own place first (an "away" label: past its arrow's tip),
  // then one card height up or down, then half a card width aside, then further out
  // (x' on x after a turn about x, y' on y and "y, 36°" beside them all read).
  const _lv = new THREE.Vector3();
  function labelRect(sp, cx, cy, pw, ph) {
    // the sprite's card on the screen, in panel pixels (sprites face the camera)
    sp.getWorldPosition(_lv).applyMatrix4(camera.matrixWorldInverse);
    const sx = sp.scale.x, sy = sp.scale.y;
    const x0 = _lv.x - cx * sx, x1 = _lv.x + (1 - cx) * sx;
    const y0 = _lv.y - cy * sy, y1 = _lv.y + (1 - cy) * sy;
    const z = _lv.z;
    const P = camera.projectionMatrix.elements;      // perspective: ndc = (P0 x, P5 y) / -z
    const X = (x) => ((P[0] * x) / -z + 1) * pw / 2, Y = (y) => (1 - (P[5] * y) / -z) * ph / 2;
    return { left: X(x0), right: X(x1), top: Y(y1), bottom: Y(y0) };
  }
  function meets(a, b) {
    return Math.min(a.right, b.right) - Math.max(a.left, b.left) > 0.5
      && Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 0.5;
  }
  const PLACES = [[0, 0], [0, 1.05], [0, -1.05], [0.55, 0], [-0.55, 0], [0.55, 1.05],
    [-0.55, 1.05], [0.55, -1.05], [-0.55, -1.05], [0, 2.1], [0, -2.1], [1.1, 0], [-1.1, 0]];
  function declutter(panel, pw, ph) {
    for (const sp of panel.away) placeAway(sp);
    const placed = [];
    for (const sp of panel.labels) {
      if (!sp.userData.text || !sp.userData.text()) continue;
      let visible = true;
      for (let o = sp; o; o = o.parent) if (!o.visible) { visible = false; break; }
      if (!visible) continue;
      const base = sp.userData.away ? sp.center.clone() : sp.userData.base;
      let best = null, bestHits = Infinity;
      for (const [dx, dy] of PLACES) {
        const cx = base.x - dx, cy = base.y - dy;
        const r = labelRect(sp, cx, cy, pw, ph);
        const inside = r.left >= 0 && r.top >= 0 && r.right <= pw && r.bottom <= ph;
        const hits = placed.filter((q) => meets(q, r)).length + (inside ? 0 : 0.5);
        if (hits < bestHits) { best = [cx, cy, r]; bestHits = hits; }
        if (hits === 0) break;
      }
      sp.center.set(best[0], best[1]);
      placed.push(best[2]);
    }
  }

  // what the tests measure at the home view: per panel, the screen box of what is drawn
  // (the vertices of every visible mesh and line, labels left out) and every label's card
  const _bv = new THREE.Vector3();
  function layoutReport() {
    const n = Math.max(panels.length, 1);
    const pw = size.w / n, ph = size.h;
    camera.updateMatrixWorld();
    return panels.map((p) => {
      let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
      p.scene.updateMatrixWorld(true);
      p.scene.traverseVisible((o) => {
        if (o.isSprite || o.isLight || !o.geometry) return;
        eachVertex(o, (v) => {
          _bv.copy(v).project(camera);
          const X = (_bv.x + 1) * pw / 2, Y = (1 - _bv.y) * ph / 2;
          x0 = Math.min(x0, X); x1 = Math.max(x1, X); y0 = Math.min(y0, Y); y1 = Math.max(y1, Y);
        });
      });
      const labels = [];
      for (const sp of p.labels) {
        if (!sp.userData.text || !sp.userData.text()) continue;
        let visible = true;
        for (let o = sp; o; o = o.parent) if (!o.visible) { visible = false; break; }
        if (!visible) continue;
        labels.push({ text: sp.userData.text(), ...labelRect(sp, sp.center.x, sp.center.y, pw, ph) });
      }
      return { width: pw, height: ph, objects: { left: x0, top: y0, right: x1, bottom: y1 },
        labels, distance: camera.position.distanceTo(controls.target), fitRadius,
        allLabels: p.labels.length };
    });
  }
  root.rotlabLayout = () => { draw(); return layoutReport(); };

  let lines = [];
  function buildPanels() {
    for (const p of panels) { p.title.remove(); p.legend.remove(); }
    panels = [];
    const specs = model.get("panels");
    specs.forEach((spec, i) => {
      const scene = new THREE.Scene();
      const title = document.createElement("div");
      title.className = "rs-title";
      const legend = document.createElement("div");
      legend.className = "rs-legend";
      title.appendChild(document.createElement("span"));
      view.appendChild(title);
      view.appendChild(legend);
      panels.push({ scene, title, legend, bodies: [], away: [], axisLabels: [], labels: [],
        spec: null });
    });
    layoutOverlays();
  }
  function updatePanelTexts() {
    const specs = model.get("panels");
    panels.forEach((p, i) => {
      const spec = specs[i] || {};
      const t = p.title.firstChild;
      t.textContent = spec.title || "";
      t.style.display = spec.title ? "" : "none";
      t.style.borderBottomColor = spec.title_color || "transparent";
      p.legend.innerHTML = "";
      for (const [text, color] of spec.legend || []) {
        const row = document.createElement("div");
        const span = document.createElement("span");
        const swatch = document.createElement("i");
        swatch.style.background = color;
        swatch.setAttribute("aria-hidden", "true");
        span.appendChild(swatch);
        span.appendChild(document.createTextNode(text));
        row.appendChild(span);
        p.legend.appendChild(row);
      }
    });
  }
  function layoutOverlays() {
    const n = Math.max(panels.length, 1);
    panels.forEach((p, i) => {
      p.title.style.left = `${(100 * i) / n}%`;
      p.title.style.width = `${100 / n}%`;
      p.legend.style.left = `calc(${(100 * i) / n}% + 6px)`;
    });
  }

  // one directional light per panel, following the camera (lit from over the shoulder)
  const lights = [];
  function buildObjects() {
    lights.length = 0;
    for (const p of panels) {
      for (const c of [...p.scene.children]) p.scene.remove(c);
      p.scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 1.5));
      const sun = new THREE.DirectionalLight(0xffffff, 1.7);
      lights.push(sun);
      p.scene.add(sun);
      p.bodies = [];
      p.away = [];
      p.axisLabels = [];
      p.labels = [];
    }
    if (keyGrab) setKeyGrab(-1);
    objects = {};
    lines = [];
    for (const spec of model.get("objects")) {
      const make = KINDS[spec.kind];
      if (!make) { console.warn("rotlab scene: unknown kind", spec.kind); continue; }
      const api = make(spec);
      const panel = panels[spec.panel || 0];
      if (!panel) continue;
      panel.scene.add(api.node);
      if (api.node instanceof Line2) lines.push(api.node);
      if (api.node.userData && api.node.userData.away) panel.away.push(api.node);
      api.node.traverse((c) => {
        if (c.userData.axisLabel) panel.axisLabels.push(c);
        if (c.userData.label) panel.labels.push(c);
      });
      if (api.pick) panel.bodies.push([api.pick, spec.id, !!spec.grab]);
      objects[spec.id] = { api, json: null, panel: spec.panel || 0, name: spec.name };
    }
    root.setAttribute("data-grabbable",
      String(panels.reduce((n, p) => n + p.bodies.filter((b) => b[2]).length, 0)));
    root.setAttribute("data-panels", String(panels.length));
    applyState(true);
    fitRadius = boundingRadius();
  }
  function applyState(force) {
    const state = model.get("state");
    for (const [id, s] of Object.entries(state)) {
      const o = objects[id];
      if (!o) continue;
      const json = JSON.stringify(s);
      if (!force && json === o.json) continue;
      o.json = json;
      o.api.node.visible = s.visible !== false;   // a kind may hide itself (a zero arrow)
      o.api.set(s);
    }
    // new poses from the kernel: draw now, not at the next animation frame (up to 16 ms
    // later), so that the picture follows the slider as soon as the numbers arrive
    if (force) requestDraw(); else draw();
  }

  // the canvas size: the room the container gives, at most `width`, the ratio of
  // `width` x `height` kept; a ResizeObserver follows the container (browser zoom, the file
  // browser opened, a narrow window)
  const size = { w: 0, h: 0 };
  function sizeCanvas() {
    const W = model.get("width"), H = model.get("height");
    root.style.maxWidth = `${W + 2}px`;
    const room = Math.floor(root.clientWidth - 2);
    const w = Math.max(40, Math.min(W, room > 0 ? room : W));
    const h = Math.max(30, Math.round((H * w) / W));
    root.classList.toggle("rs-narrow", w < NARROW_PX);
    if (w === size.w && h === size.h) return;
    size.w = w; size.h = h;
    renderer.setSize(w, h);
    root.setAttribute("data-width", String(w));
    layoutOverlays();
    requestDraw();
  }
  const resizer = typeof ResizeObserver !== "undefined"
    ? new ResizeObserver(() => sizeCanvas()) : null;
  if (resizer) resizer.observe(root);

  // ---- view: z up (default) or y up; spherical view point like matplotlib's (elev, azim).
  // The home distance fits the scene: the sphere about the origin (where the objects turn,
  // so a turn never takes one out of it) that holds everything drawn when the objects came
  // just fills the panel's narrower field of view; `distance` is used for an empty scene.
  let fitRadius = 0;
  const _fv = new THREE.Vector3(), _wv = new THREE.Vector3();
  // every vertex of a mesh or line, in world coordinates (fat lines keep theirs as
  // instanceStart / instanceEnd)
  function eachVertex(o, fn) {
    const attrs = o.geometry.attributes;
    for (const pos of [attrs.instanceStart, attrs.instanceEnd, attrs.instanceStart ? null : attrs.position]) {
      if (!pos) continue;
      for (let k = 0; k < pos.count; k++) fn(_wv.fromBufferAttribute(pos, k).applyMatrix4(o.matrixWorld));
    }
  }
  function boundingRadius() {
    let r = 0;
    for (const p of panels) {
      p.scene.updateMatrixWorld(true);
      p.scene.traverseVisible((o) => {
        if (o.isLight) return;
        if (o.isSprite) {             // a label: its point and half its card's height
          if (o.userData.text && o.userData.text())
            r = Math.max(r, o.getWorldPosition(_fv).length() + 0.5 * o.scale.y);
          return;
        }
        if (!o.geometry) return;
        eachVertex(o, (v) => { r = Math.max(r, v.length()); });
      });
    }
    return r;
  }
  function homeDistance() {
    if (!(fitRadius > 0)) return model.get("distance");
    const n = Math.max(panels.length, 1);
    // the design ratio, not the current size (rounded to whole pixels): the same home view
    // whatever width the output area gives
    const aspect = model.get("width") / n / model.get("height");
    const vf = (camera.fov * Math.PI) / 180;
    const f = Math.min(vf, 2 * Math.atan(Math.tan(vf / 2) * aspect));
    const d = (1.04 * fitRadius) / Math.sin(f / 2);
    return Math.min(controls ? controls.maxDistance : 20, Math.max(controls ? controls.minDistance : 2, d));
  }
  function homeView() {
    const up = model.get("up") === "y" ? new THREE.Vector3(0, 1, 0) : new THREE.Vector3(0, 0, 1);
    camera.up.copy(up);
    const [elev, azim] = model.get("view").map((d) => (d * Math.PI) / 180);
    const dist = homeDistance();
    const ce = Math.cos(elev), se = Math.sin(elev), ca = Math.cos(azim), sa = Math.sin(azim);
    if (model.get("up") === "y") camera.position.set(dist * ce * sa, dist * se, dist * ce * ca);
    else camera.position.set(dist * ce * ca, dist * ce * sa, dist * se);
    camera.lookAt(0, 0, 0);
    if (controls) {
      controls.target.set(0, 0, 0);
      controls.update();
    }
    requestDraw();
  }

  // ---- grab: an arcball drag on a grabbable object (listener added before OrbitControls,
  // so that a hit keeps the pointer from orbiting).
  const raycaster = new THREE.Raycaster();
  let drag = null;
  let dragCount = 0;
  function panelAt(x) {
    const n = Math.max(panels.length, 1);
    return Math.min(n - 1, Math.max(0, Math.floor((x / size.w) * n)));
  }
  function ndc(ev, i) {
    const r = canvas.getBoundingClientRect();
    const n = Math.max(panels.length, 1);
    const pw = r.width / n;
    const x = ev.clientX - r.left - i * pw, y = ev.clientY - r.top;
    return new THREE.Vector2((x / pw) * 2 - 1, -(y / r.height) * 2 + 1);
  }
  function arcballVector(ev) {
    // the point under the pointer on a virtual ball around the object's centre, in world
    const r = canvas.getBoundingClientRect();
    const rad = 0.42 * Math.min(r.width / Math.max(panels.length, 1), r.height);
    let x = (ev.clientX - drag.cx) / rad, y = -(ev.clientY - drag.cy) / rad;
    const d2 = x * x + y * y;
    let z;
    if (d2 <= 0.5) z = Math.sqrt(1 - d2);
    else z = 0.5 / Math.sqrt(d2);           // hyperbolic sheet outside the ball (Bell)
    const v = new THREE.Vector3(x, y, z).normalize();
    return v.applyQuaternion(camera.quaternion);   // camera -> world
  }
  // the grabbable body a press at (clientX, clientY) takes: the nearest body under the
  // pointer, if it can be grabbed (one in front that cannot hides those behind it)
  function pickAt(clientX, clientY) {
    const i = panelAt(clientX - canvas.getBoundingClientRect().left);
    const panel = panels[i];
    if (!panel || !panel.bodies.some((b) => b[2])) return null;
    raycaster.setFromCamera(ndc({ clientX, clientY }, i), camera);
    const hits = raycaster.intersectObjects(panel.bodies.map(([m]) => m), false);
    if (!hits.length) return null;
    const [mesh, id, grab] = panel.bodies.find(([m]) => m === hits[0].object);
    return grab ? { id, mesh, panel: i } : null;
  }
  root.rotlabPick = (x, y) => { const p = pickAt(x, y); return p ? p.id : null; };
  // a faint body (a keyframe ghost) shows brighter while it is dragged
  function highlight(mesh, on) {
    const m = mesh.material;
    if (m.userData.opacity === undefined) m.userData.opacity = m.opacity;
    const base = m.userData.opacity;
    const want = on && base < 1 ? Math.max(base, 0.5) : base;
    if (m.opacity !== want) { m.opacity = want; requestDraw(); }
  }
  canvas.addEventListener("pointerdown", (ev) => {
    if (ev.button !== 0) return;
    if (keyGrab) setKeyGrab(-1);
    const hit = pickAt(ev.clientX, ev.clientY);
    if (!hit) return;
    const { id, mesh, panel: i } = hit;
    ev.stopImmediatePropagation();
    ev.preventDefault();
    canvas.setPointerCapture(ev.pointerId);
    // centre of the ball: the world origin (where the objects turn about) on screen
    const r = canvas.getBoundingClientRect();
    const n = Math.max(panels.length, 1);
    const o = new THREE.Vector3(0, 0, 0).project(camera);
    dragCount += 1;
    highlight(mesh, true);
    drag = { id, mesh, pointer: ev.pointerId, n: dragCount,
      cx: r.left + (i + (o.x + 1) / 2) * (r.width / n), cy: r.top + ((1 - o.y) / 2) * r.height };
    drag.v0 = arcballVector(ev);
    root.style.cursor = "grabbing";
  });
  // the latest drag rotation, sent once per animation frame (however many moves come between)
  let grabPending = null;
  let grabScheduled = false;
  canvas.addEventListener("pointermove", (ev) => {
    if (!drag && ev.buttons === 0) {     // hovering: the cursor says what a press would do
      root.style.cursor = pickAt(ev.clientX, ev.clientY) ? "grab" : "";
      return;
    }
    if (!drag || ev.pointerId !== drag.pointer) return;
    ev.stopImmediatePropagation();
    const v1 = arcballVector(ev);
    const q = new THREE.Quaternion().setFromUnitVectors(drag.v0, v1);
    grabPending = { id: drag.id, q: [q.w, q.x, q.y, q.z], drag: drag.n };
    if (!grabScheduled) {
      grabScheduled = true;
      requestAnimationFrame(() => {
        grabScheduled = false;
        if (!grabPending) return;
        const pending = grabPending;
        grabPending = null;
        sendGrab(pending);
      });
    }
  });
  const endDrag = (ev) => {
    if (!drag || ev.pointerId !== drag.pointer) return;
    highlight(drag.mesh, false);
    drag = null;
    root.style.cursor = "";
  };
  canvas.addEventListener("pointerup", endDrag);
  canvas.addEventListener("pointercancel", endDrag);
  function sendGrab(g) {
    model.set("grab", g);
    model.save_changes();
  }

  let controls = null;
  controls = new OrbitControls(camera, canvas);
  controls.enableDamping = false;
  controls.enablePan = false;
  controls.minDistance = 2;
  controls.maxDistance = 20;
  controls.addEventListener("change", () => {
    requestDraw();
  });
  // the directional lights follow the camera
  const keepLights = () => {
    const p = camera.position.clone();
    const side = new THREE.Vector3().crossVectors(camera.up, p).normalize();
    for (const l of lights) l.position.copy(p).addScaledVector(side, 0.6 * p.length())
      .addScaledVector(camera.up, 0.5 * p.length());
  };
  controls.addEventListener("change", keepLights);
  resetBtn.addEventListener("click", () => { homeView(); keepLights(); });

  // ---- keyboard (the canvas focused): arrows orbit, + and - zoom, 0 or Home resets the
  // view; g turns keyboard grab on (the next grabbable object at each press, then off;
  // Esc: off): the arrows then turn that object about the screen's axes, sent as `grab`
  // exactly as a mouse drag is (the rotation since the grab began, one drag number), so
  // that the numbers follow the same way. Shift: bigger steps.
  const _off = new THREE.Vector3(), _toY = new THREE.Quaternion(), _sph = new THREE.Spherical();
  function orbit(dAzim, dElev) {
    _off.copy(camera.position).sub(controls.target);
    _toY.setFromUnitVectors(camera.up, Y_AXIS);
    _off.applyQuaternion(_toY);
    _sph.setFromVector3(_off);
    _sph.theta -= dAzim;
    _sph.phi = Math.min(Math.PI - 1e-3, Math.max(1e-3, _sph.phi - dElev));
    _off.setFromSpherical(_sph).applyQuaternion(_toY.invert());
    camera.position.copy(controls.target).add(_off);
    camera.lookAt(controls.target);
    controls.update();
  }
  function zoom(f) {
    _off.copy(camera.position).sub(controls.target);
    const d = Math.min(controls.maxDistance, Math.max(controls.minDistance, _off.length() * f));
    camera.position.copy(controls.target).addScaledVector(_off.normalize(), d);
    controls.update();
  }
  function grabbables() {
    return panels.flatMap((p) => p.bodies.filter((b) => b[2]).map((b) => ({ mesh: b[0], id: b[1] })));
  }
  let keyGrab = null;          // {id, mesh, n, q: THREE.Quaternion (since the grab began)}
  let keyGrabIndex = -1;
  function setKeyGrab(index) {
    if (keyGrab) highlight(keyGrab.mesh, false);
    const all = grabbables();
    keyGrab = null;
    keyGrabIndex = index >= 0 && index < all.length ? index : -1;
    if (keyGrabIndex >= 0) {
      const { id, mesh } = all[keyGrabIndex];
      dragCount += 1;
      keyGrab = { id, mesh, n: dragCount, q: new THREE.Quaternion() };
      highlight(mesh, true);
      const name = (objects[id] && objects[id].name) || "object";
      mode.textContent = `grab: arrows turn the ${name} · g: ${all.length > 1 ? "next" : "done"}`;
    } else {
      mode.textContent = all.length ? "" : "nothing to grab here";
      if (!all.length) setTimeout(() => { if (!keyGrab) mode.textContent = ""; }, 2500);
    }
    root.setAttribute("data-key-grab", keyGrab ? keyGrab.id : "");
  }
  const _axis = new THREE.Vector3(), _dq = new THREE.Quaternion();
  function turnGrabbed(dRight, dUp) {
    // right/left: about the screen's up axis; up/down: about its right axis (the top away)
    if (dRight) {
      _axis.set(0, 1, 0).applyQuaternion(camera.quaternion);
      keyGrab.q.premultiply(_dq.setFromAxisAngle(_axis, dRight));
    }
    if (dUp) {
      _axis.set(1, 0, 0).applyQuaternion(camera.quaternion);
      keyGrab.q.premultiply(_dq.setFromAxisAngle(_axis, -dUp));
    }
    const q = keyGrab.q.normalize();
    sendGrab({ id: keyGrab.id, q: [q.w, q.x, q.y, q.z], drag: keyGrab.n });
  }
  canvas.addEventListener("keydown", (ev) => {
    if (ev.altKey || ev.ctrlKey || ev.metaKey) return;
    const step = ((ev.shiftKey ? 15 : 5) * Math.PI) / 180;
    const arrows = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
    const k = ev.key;
    if (arrows[k]) {
      const [dx, dy] = arrows[k];
      if (keyGrab) turnGrabbed(dx * step, dy * step);
      else orbit(dx * step, dy * step);
    } else if (k === "+" || k === "=") zoom(1 / 1.15);
    else if (k === "-" || k === "_") zoom(1.15);
    else if (k === "0" || k === "Home") { homeView(); keepLights(); }
    else if (k === "g" || k === "G") setKeyGrab(keyGrab ? keyGrabIndex + 1 : 0);
    else if (k === "Escape" && keyGrab) setKeyGrab(-1);
    else return;
    ev.preventDefault();
    ev.stopPropagation();
  });
  canvas.addEventListener("blur", () => { if (keyGrab) setKeyGrab(-1); });

  function updateHint() {
    hint.textContent = model.get("hint");
  }
  let descTimer = 0;
  function updateLabel() {
    root.setAttribute("aria-label", model.get("label") || "3D view");
    canvas.setAttribute("aria-label", model.get("label") || "3D view");
  }
  function updateDescription() {      // polite: the latest text, once the changes pause
    clearTimeout(descTimer);
    descTimer = setTimeout(() => { desc.textContent = model.get("description"); }, 600);
  }

  showUp();
  buildPanels();
  updatePanelTexts();
  buildObjects();
  sizeCanvas();
  homeView();
  keepLights();
  updateHint();
  updateLabel();
  desc.textContent = model.get("description");

  const onObjects = () => {
    const first = !(fitRadius > 0);
    buildObjects();
    if (first) homeView();          // the objects came after the first frame: frame them
    keepLights();
  };
  const onPanels = () => {
    if (model.get("panels").length !== panels.length) { buildPanels(); onObjects(); }
    updatePanelTexts();
    layoutOverlays();
  };
  const onState = () => applyState(false);
  const onUp = () => { showUp(); homeView(); keepLights(); };
  model.on("change:objects", onObjects);
  model.on("change:panels", onPanels);
  model.on("change:state", onState);
  model.on("change:width", sizeCanvas);
  model.on("change:height", sizeCanvas);
  model.on("change:up", onUp);
  model.on("change:view", onUp);
  model.on("change:hint", updateHint);
  model.on("change:label", updateLabel);
  model.on("change:description", updateDescription);

  return () => {
    model.off("change:objects", onObjects);
    model.off("change:panels", onPanels);
    model.off("change:state", onState);
    model.off("change:width", sizeCanvas);
    model.off("change:height", sizeCanvas);
    model.off("change:up", onUp);
    model.off("change:view", onUp);
    model.off("change:hint", updateHint);
    model.off("change:label", updateLabel);
    model.off("change:description", updateDescription);
    if (resizer) resizer.disconnect();
    clearTimeout(descTimer);
    controls.dispose();
    renderer.dispose();
    renderer.forceContextLoss();
  };
}

export default { render };
