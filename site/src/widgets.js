// The course website's widget manager (site/build.mjs -> site/js/widgets-site.js, committed):
// what @jupyter-widgets/html-manager's embed-amd.js (3.6 MB, 2.8 MB trimmed) does for a page,
// with only what the site's pages need. Loaded by site/js/rotlab-widgets.js.
//
// - The manager is html-manager's HTMLManager without its output-area and rendermime parts
//   (no page of the site shows an Output widget: every figure is a saved image) and without
//   ipywidgets 7 (every page is saved by ipywidgets 8).
// - ipywidgets 8's base and the control families the explorers are made of (boxes, HTML text,
//   sliders, check boxes, drop-downs, toggle buttons; with their siblings in the same files:
//   int sliders, Play, text fields, buttons, jslink, ...). tools/build_site.py stops the build if a page names
//   a class of @jupyter-widgets/base or /controls that this bundle does not hold.
// - Any other module (anywidget) comes from the loader passed to renderWidgets.
// - The state is not validated against the JSON schema (html-manager uses ajv, ~120 KB):
//   the pages are made by this site's build, from ipywidgets' own saved state.
// - CSS: lab variables + ipywidgets' widget CSS + lumino's base widget CSS (widgets-site.css).
//   Not the icon font (Font Awesome 5, ~0.5 MB with its fonts): the theme's Font Awesome
//   script draws the few icons the site uses.
import * as base from "@jupyter-widgets/base";
import { ManagerBase } from "@jupyter-widgets/base-manager";
import { MessageLoop } from "@lumino/messaging";
import { Widget } from "@lumino/widgets";
import * as bool from "@jupyter-widgets/controls/lib/widget_bool";
import * as box from "@jupyter-widgets/controls/lib/widget_box";
import * as description from "@jupyter-widgets/controls/lib/widget_description";
import * as float from "@jupyter-widgets/controls/lib/widget_float";
import * as int from "@jupyter-widgets/controls/lib/widget_int";
import * as selection from "@jupyter-widgets/controls/lib/widget_selection";
import * as string from "@jupyter-widgets/controls/lib/widget_string";
import * as core from "@jupyter-widgets/controls/lib/widget_core";
import * as button from "@jupyter-widgets/controls/lib/widget_button";
import * as link from "@jupyter-widgets/controls/lib/widget_link";
import "@lumino/widgets/style/widget.css";
import "@jupyter-widgets/controls/css/widgets.css";

const controls = { ...core, ...description, ...bool, ...box, ...float, ...int, ...selection, ...string,
                   ...button, ...link };

class SiteManager extends ManagerBase {
  constructor(loader) {
    super();
    this.loader = loader;
    this._viewList = new Set();
    window.addEventListener("resize", () => {
      this._viewList.forEach((view) => {
        MessageLoop.postMessage(view.luminoWidget, Widget.ResizeMessage.UnknownSize);
      });
    });
  }

  async display_view(view, el) {
    let v;
    try {
      v = await view;
    } catch (error) {
      const msg = `Could not create a view for ${view}`;
      console.error(msg, error);
      const ModelCls = base.createErrorWidgetModel(error, msg);
      v = new base.ErrorWidgetView({ model: new ModelCls() });
      v.render();
    }
    Widget.attach(v.luminoWidget, el);
    this._viewList.add(v);
    v.once("remove", () => this._viewList.delete(v));
  }

  _get_comm_info() {
    return Promise.resolve({});
  }

  _create_comm() {
    return Promise.resolve({ on_close() {}, on_msg() {}, close() {} });
  }

  loadClass(className, moduleName, moduleVersion) {
    let module;
    if (moduleName === "@jupyter-widgets/base") module = Promise.resolve(base);
    else if (moduleName === "@jupyter-widgets/controls") module = Promise.resolve(controls);
    else module = Promise.resolve(this.loader(moduleName, moduleVersion));
    return module.then((m) => m[className] || Promise.reject(new Error(
      `rotlab site: no class ${className} in ${moduleName}@${moduleVersion} (site/src/widgets.js)`)));
  }
}

// Draw every widget view of the page (its <script type="application/vnd.jupyter.widget-view+json">
// tags) from the page's saved state, as html-manager's renderWidgets does.
export async function renderWidgets(loader, element = document.documentElement) {
  const states = element.querySelectorAll('script[type="application/vnd.jupyter.widget-state+json"]');
  await Promise.all(Array.from(states).map(async (tag) => {
    const manager = new SiteManager(loader);
    const models = await manager.set_state(JSON.parse(tag.textContent));
    const views = element.querySelectorAll('script[type="application/vnd.jupyter.widget-view+json"]');
    await Promise.all(Array.from(views).map(async (viewtag) => {
      const { model_id } = JSON.parse(viewtag.textContent);
      const model = models.find((m) => m.model_id === model_id);
      if (model === undefined || viewtag.parentElement === null) return;
      const div = document.createElement("div");
      div.className = "widget-subarea";
      viewtag.parentElement.insertBefore(div, viewtag);
      await manager.display_view(manager.create_view(model), div);
    }));
  }));
}

export { base };
export { default as sanitize } from "./sanitize.js";      // for tests/test_site.py
