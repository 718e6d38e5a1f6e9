// The course website's widget set-up, loaded after require.js and before the widget manager
// (site/conf.py, nb_ipywidgets_js). Everything comes from the site's own _static folder:
// - require.js finds anywidget's front end (copied from the anywidget Python package) here;
// - every 3D scene's saved widget state carries a three-line _esm that imports the one
//   shared scene module (window.ROTLAB_SCENE_URL), instead of its own copy of the bundle.
(function () {
  var me = document.currentScript && document.currentScript.src;
  var base = new URL(".", me || document.baseURI).href;        // .../_static/rotlab/
  window.ROTLAB_SCENE_URL = base + "scene-site.js";
  if (window.requirejs) {
    window.requirejs.config({ paths: { anywidget: base + "../vendor/anywidget/index" } });
  }
})();
