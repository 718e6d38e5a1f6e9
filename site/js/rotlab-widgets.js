// The course website's widget set-up, loaded after require.js and before the widget manager
// (site/conf.py, nb_ipywidgets_js). Everything comes from the site's own _static folder:
// - require.js finds anywidget's front end (copied from the anywidget Python package) here;
// - every 3D scene's saved widget state carries a three-line _esm that imports the one
//   shared scene module (window.ROTLAB_SCENE_URL), instead of its own copy of the bundle.
(function () {
  // The theme's Font Awesome script turns each <i class="fa ..."> into an <svg>; the Play
  // control then loses the <i> it switches between play and pause (it throws on a click).
  // "nest" puts the svg inside the <i> instead (read by fontawesome.js, which runs deferred).
  window.FontAwesomeConfig = Object.assign(window.FontAwesomeConfig || {}, { autoReplaceSvg: "nest" });
  var me = document.currentScript && document.currentScript.src;
  var base = new URL(".", me || document.baseURI).href;        // .../_static/rotlab/
  window.ROTLAB_SCENE_URL = base + "scene-site.js";
  if (window.requirejs) {
    // The widget manager's modules are defined by name in embed-amd.js, and each one's styles
    // look for their fonts in the folder of the module's path: all mapped to that file, so
    // that the fonts are found beside it, in vendor/html-manager/.
    var manager = base + "../vendor/html-manager/embed-amd";
    var paths = { anywidget: base + "../vendor/anywidget/index" };
    ["base", "base7", "controls", "controls7", "output", "html-manager",
     "html-manager/dist/libembed-amd"].forEach(function (name) {
      paths["@jupyter-widgets/" + name] = manager;
    });
    window.requirejs.config({ paths: paths });
  }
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
})();
