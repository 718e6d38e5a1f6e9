// Build the scene bundle: js/src/scene.js + three.js -> rotlab/static/scene.js (one ES module).
// `npm run build` (or `node build.mjs`); `node build.mjs --outfile PATH` writes elsewhere
// (tests/test_scene_bundle.py rebuilds into a temporary file and compares).
import * as esbuild from "esbuild";
import { fileURLToPath } from "node:url";
import path from "node:path";

const here = path.dirname(fileURLToPath(import.meta.url));
const i = process.argv.indexOf("--outfile");
const outfile = i > 0 ? process.argv[i + 1] : path.join(here, "..", "rotlab", "static", "scene.js");

await esbuild.build({
  entryPoints: [path.join(here, "src", "scene.js")],
  bundle: true,
  format: "esm",
  minify: true,
  target: "es2020",
  legalComments: "eof",
  charset: "utf8",
  outfile,
  logLevel: "warning",
});
