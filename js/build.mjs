// Build the scene bundle: js/src/scene.js + three.js -> rotlab/static/scene.js (one ES module).
// `npm run build` (or `node build.mjs`); `node build.mjs --outfile PATH` writes elsewhere
// (tests/test_scene_bundle.py rebuilds into a temporary file and compares).
//
// One three.js per page. anywidget imports each widget's `_esm` afresh (a new blob: URL per
// model), so a plain bundle would evaluate a copy of three.js for every scene on the page (the
// console's "WARNING: Multiple instances of Three.js being imported."; a second copy of its
// classes, shaders and caches each time). The bundle is therefore built as a function (esbuild's
// IIFE) that the module runs only the first time a page imports it: the result is kept on
// `globalThis` under a key named after the bundle's own hash, and every later import of the same
// bundle returns that one module. A different bundle (a course update, another rotlab) has
// another key and runs on its own.
import * as esbuild from "esbuild";
import { createHash } from "node:crypto";
import { writeFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import path from "node:path";

const here = path.dirname(fileURLToPath(import.meta.url));
const i = process.argv.indexOf("--outfile");
const outfile = i > 0 ? process.argv[i + 1] : path.join(here, "..", "rotlab", "static", "scene.js");
const NAME = "__rotlabSceneModule";

const built = await esbuild.build({
  entryPoints: [path.join(here, "src", "scene.js")],
  bundle: true,
  format: "iife",
  globalName: NAME,
  minify: true,
  target: "es2020",
  legalComments: "eof",
  charset: "utf8",
  write: false,
  logLevel: "warning",
});
const body = built.outputFiles[0].text;
const key = `__rotlabScene_${createHash("sha256").update(body).digest("hex").slice(0, 16)}`;
const out =
  `// rotlab's 3D scene (js/src/scene.js + three.js, built by js/build.mjs): evaluated once per page.\n` +
  `const rotlabScene=globalThis[${JSON.stringify(key)}]||(globalThis[${JSON.stringify(key)}]=(()=>{${body}\nreturn ${NAME}})());\n` +
  `export default rotlabScene.default;\n`;
writeFileSync(outfile, out);
