// The course website's equations and the keyboard (site/conf.py, html_js_files; deferred).
// MathJax leaves every equation out of the tab order here (its inTabOrder setting: with it,
// up to 88 Tab presses came before a page's first scene). A display equation wider than the
// column scrolls sideways in its own box: that box alone goes in the tab order, so that the
// keyboard can reach and scroll it (axe-core: scrollable-region-focusable). Checked after
// MathJax's first typesetting and again when the window changes size (a phone turned).
// (On a page without equations this does nothing.)
(function () {
  function mark() {
    document.querySelectorAll("mjx-container[display='true'], mjx-container[display]").forEach(function (el) {
      var wide = el.scrollWidth > el.clientWidth + 1;
      if (wide && !el.hasAttribute("tabindex")) {
        el.setAttribute("tabindex", "0");
        el.dataset.rotlabScroll = "";
      } else if (!wide && el.dataset.rotlabScroll !== undefined) {
        el.removeAttribute("tabindex");
        delete el.dataset.rotlabScroll;
      }
    });
  }
  function loaded() {
    var mj = window.MathJax;
    return mj && mj.startup && mj.startup.promise;
  }
  // MathJax is loaded (a deferred script before this one), or on a page with widgets it comes
  // after them (site/js/rotlab-widgets.js says when)
  if (loaded()) loaded().then(mark);
  else document.addEventListener("rotlab:mathjax", function () { if (loaded()) loaded().then(mark); });
  var timer = 0;
  window.addEventListener("resize", function () {
    clearTimeout(timer);
    timer = setTimeout(mark, 200);
  });
})();
