// Build the course website's widget manager: site/src/widgets.js + ipywidgets 8 (pinned by
// site/package-lock.json) -> site/js/widgets-site.js and widgets-site.css, committed: `make site`
// needs no bundler. `node build.mjs` after a change to site/src or to site/package.json;
// `node build.mjs --outdir DIR` writes elsewhere (tests/test_site.py rebuilds and compares).
import * as esbuild from "esbuild";
import { fileURLToPath } from "node:url";
import path from "node:path";

const here = path.dirname(fileURLToPath(import.meta.url));
const i = process.argv.indexOf("--outdir");
const outdir = i > 0 ? process.argv[i + 1] : path.join(here, "js");

const result = await esbuild.build({
  entryPoints: { "widgets-site": path.join(here, "src", "widgets.js") },
  bundle: true,
  format: "esm",
  minify: true,
  target: "es2020",
  legalComments: "eof",
  charset: "utf8",
  outdir,
  metafile: process.argv.includes("--sizes"),
  // ipywidgets' sources read process.env in a few places (webpack defines it)
  define: { "process.env.NODE_ENV": '"production"' },
  // sanitize-html (and postcss, htmlparser2, ...: ~200 KB) replaced by a DOM-based one with the
  // same rules (site/src/sanitize.js): the manager needs it for HTML descriptions only
  plugins: [{
    name: "sanitize-html",
    setup(b) {
      b.onResolve({ filter: /^sanitize-html$/ }, () => ({ path: path.join(here, "src", "sanitize.js") }));
    },
  }],
  logLevel: "warning",
});
if (result.metafile) console.log(await esbuild.analyzeMetafile(result.metafile));
