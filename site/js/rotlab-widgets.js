// The course website's widget loader: the one script of a page with widgets (site/conf.py,
// nb_ipywidgets_js), `async`: it never holds up the page's text, and starts its downloads
// early. Everything comes from the site's own _static folder. At once, side by side:
// - the site's widget manager (widgets-site.js, 0.49 MB: ipywidgets 8's base and controls
//   and a small manager, built from site/src by site/build.mjs) and its stylesheet;
// - anywidget's front end (vendor/anywidget/index.js, made an ES module by tools/build_site.py);
// - the shared 3D scene module (scene-site.js, which imports scene.js): every scene's saved
//   _esm is a short module that imports it (window.ROTLAB_SCENE_URL). anywidget gives a model
//   a limited time to load its module before it logs "[anywidget] Failed to initialize
//   model.": it is handed anywidget only once the scene module is loaded, so that the module
//   a model imports is already there.
// The widgets are drawn as soon as the page is parsed and those are loaded (not on the
// window's load event, which would wait for every image and script).
// MathJax (1.2 MB with its fonts) starts once those files are in, not beside them: on a slow
// line it would take a third of the line until the first scene (tools/build_site.py leaves its
// script tag inert, data-rotlab-later, on a page with widgets; this script adds it, and says
// so with the event "rotlab:mathjax" when it is loaded: site/js/rotlab-maths.js waits for it).
(function () {
  var me = document.currentScript;
  var base = new URL(".", (me && me.src) || document.baseURI).href;        // .../_static/rotlab/
  var vendor = base + "../vendor/";
  // The theme's Font Awesome script turns each <i class="fa ..."> into an <svg>; the Play
  // control then loses the <i> it switches between play and pause (it throws on a click).
  // "nest" puts the svg inside the <i> instead (fontawesome.js also reads it from this
  // script's data-auto-replace-svg attribute, which runs before this script does).
  window.FontAwesomeConfig = Object.assign(window.FontAwesomeConfig || {}, { autoReplaceSvg: "nest" });
  window.ROTLAB_SCENE_URL = base + "scene-site.js";
  var sceneReady = import(window.ROTLAB_SCENE_URL);
  var managerReady = import(base + "widgets-site.js");
  var frontEndReady = import(vendor + "anywidget/index.js");
  var styleReady = new Promise(function (resolve) {
    var link = document.createElement("link");
    link.rel = "stylesheet";
    link.href = base + "widgets-site.css";
    link.onload = link.onerror = function () { resolve(); };
    document.head.appendChild(link);
  });

  // ipywidgets typesets the math in a control's label with MathJax 2's MathJax.Hub.Queue;
  // the site has MathJax 3: give whichever MathJax object the page holds a Hub that hands
  // the element to MathJax 3's typesetPromise.
  function withHub(mj) {
    if (mj && typeof mj === "object" && !mj.Hub) {
      mj.Hub = { Queue: function (cmd) {
        var el = cmd && cmd[2];
        if (el && window.MathJax && window.MathJax.typesetPromise) {
          window.MathJax.typesetPromise([el]).catch(function () {});
        }
      } };
    }
    return mj;
  }
  var current = withHub(window.MathJax);
  Object.defineProperty(window, "MathJax", {
    configurable: true,
    get: function () { return current; },
    set: function (v) { current = withHub(v); },
  });

  // parsed: the page's widget views are all in the document (readyState "interactive" comes
  // before the deferred scripts run; DOMContentLoaded after them)
  var parsed = new Promise(function (resolve) {
    if (document.readyState !== "loading") return resolve();
    document.addEventListener("readystatechange", function () {
      if (document.readyState !== "loading") resolve();
    });
  });
  function later() {
    document.querySelectorAll("script[data-rotlab-later]").forEach(function (inert) {
      var s = document.createElement("script");
      s.src = inert.dataset.rotlabLater;
      s.onload = function () { document.dispatchEvent(new Event("rotlab:mathjax")); };
      inert.replaceWith(s);
    });
  }
  Promise.all([managerReady, frontEndReady, styleReady, sceneReady]).then(later, later);

  Promise.all([managerReady, frontEndReady, styleReady, parsed]).then(function (loaded) {
    var manager = loaded[0];
    var anywidget = loaded[1].default(manager.base);     // {AnyModel, AnyView}
    return manager.renderWidgets(function (name) {
      if (name === "anywidget") return sceneReady.then(function () { return anywidget; });
      return Promise.reject(new Error("rotlab site: no widget module " + name + " on this site"));
    });
  }).catch(function (err) { console.error("rotlab site: the widgets could not be drawn", err); });
})();
