// The course website's widget loader: the one script of a page with widgets (site/conf.py,
// nb_ipywidgets_js), `async`: it never holds up the page's text, and starts its downloads
// early. Everything comes from the site's own _static folder. In order:
// 1. the shared 3D scene module (scene-site.js, which imports scene.js) is fetched and run at
//    once: every scene's saved _esm is a three-line module that imports it
//    (window.ROTLAB_SCENE_URL), and anywidget gives a model 2 s to load its module before it
//    logs "[anywidget] Failed to initialize model." (on a slow line or a busy phone that takes
//    longer): anywidget's front end is handed to the widget manager only once the scene module
//    is loaded, so that the module a model imports is already there;
// 2. require.js, then the widget manager (vendor/html-manager/embed-amd.js, 2.8 MB), added
//    to the page by this script: they load beside the page's own deferred scripts (the theme's,
//    MathJax) instead of before them;
// 3. the widgets are drawn as soon as the page is parsed and the manager is loaded (the
//    manager's own trigger, the window's load event, would wait for every image and script).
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

  function load(src) {
    return new Promise(function (resolve, reject) {
      var s = document.createElement("script");
      s.src = src;
      s.async = false;
      s.onload = resolve;
      s.onerror = function () { reject(new Error("rotlab: could not load " + src)); };
      document.head.appendChild(s);
    });
  }
  // parsed: the page's widget views are all in the document (readyState "interactive" comes
  // before the deferred scripts run; DOMContentLoaded after them)
  var parsed = new Promise(function (resolve) {
    if (document.readyState !== "loading") return resolve();
    document.addEventListener("readystatechange", function () {
      if (document.readyState !== "loading") resolve();
    });
  });
  // both fetched at once, run in this order (async = false)
  var requireLoaded = load(vendor + "require.min.js");
  var managerLoaded = load(vendor + "html-manager/embed-amd.js");
  Promise.all([requireLoaded, managerLoaded, parsed]).then(function () {
    // The widget manager's modules are defined by name in embed-amd.js, and each one's styles
    // look for their fonts in the folder of the module's path: all mapped to that file, so
    // that the fonts are found beside it, in vendor/html-manager/.
    var manager = vendor + "html-manager/embed-amd";
    var paths = { "anywidget-front-end": vendor + "anywidget/index" };
    ["base", "controls", "output", "html-manager", "html-manager/dist/libembed-amd"].forEach(
      function (name) { paths["@jupyter-widgets/" + name] = manager; });
    // waitSeconds 0: no load timeout (require.js gives up on a module after 7 s by default)
    window.requirejs.config({ paths: paths, waitSeconds: 0 });
    // "anywidget" (the module the scenes' saved state names) is anywidget's front end, handed
    // out once the scene module is loaded: a require.js loader plugin waits for it.
    window.define("rotlab-scene-ready", [], function () {
      return { load: function (name, req, onload) {
        sceneReady.then(function () { onload(true); }, function (err) { onload.error(err); });
      } };
    });
    window.define("anywidget", ["rotlab-scene-ready!", "anywidget-front-end"],
                  function (_, frontEnd) { return frontEnd; });
    window.requirejs(["@jupyter-widgets/html-manager/dist/libembed-amd"], function (embed) {
      embed.renderWidgets();
    });
  });
})();
