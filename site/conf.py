"""Sphinx configuration of the course website (``make site``; tools/build_site.py).

Sphinx + myst-nb + sphinx-book-theme: they build offline from PyPI packages alone.
tools/build_site.py copies the notebooks into the source folder, runs Sphinx with this
configuration and then post-processes the pages (the 3D scenes' shared code, the lookup
tables of the one-control explorers, the run links).
Nothing on a page comes from outside the site: MathJax is vendored from npm
(site/package.json) into ``_static/vendor``, the widget manager is the site's own build
(site/src, site/build.mjs: ``site/js/widgets-site.js``).
"""

import os

project = "rotlab: 3D rotations for computer graphics"
author = "The rotlab developers"
copyright = "the rotlab developers (MIT licence)"

extensions = ["myst_nb"]
myst_enable_extensions = ["dollarmath", "amsmath"]
exclude_patterns = ["_build", "**.ipynb_checkpoints"]

# Execute every lecture notebook at each build (its widget state is saved for the page);
# the exercise notebooks are shown as the learner gets them, unexecuted.
nb_execution_mode = "force"
nb_execution_excludepatterns = ["exercises/*"]
nb_execution_timeout = 300
nb_execution_raise_on_error = True
nb_merge_streams = True

# MathJax 3 from npm (tex-chtml and its fonts), not from a CDN.
mathjax_path = "vendor/mathjax/tex-chtml.js"
# One script on a page with widgets, async (site/js/rotlab-widgets.js): it loads the site's
# own widget manager (site/js/widgets-site.js, built from site/src), anywidget's front end and
# the scene module without holding up the page's text, and draws the widgets. The manager loads
# no widget module from anywhere else (a page naming one logs an error: tests/test_site.py).
# data-auto-replace-svg: read by the theme's Font Awesome script (see rotlab-widgets.js).
nb_ipywidgets_js = {
    "rotlab/rotlab-widgets.js": {"async": "async", "data-auto-replace-svg": "nest"},
}
# Equations out of the keyboard's tab order (MathJax puts each in it by default: up to 88 Tab
# presses on a page before its first scene); the menu still opens on a right click, and a
# display equation wider than the page scrolls in its own box, which the keyboard reaches
# (site/js/rotlab-maths.js puts that box in the tab order).
mathjax3_config = {"options": {"menuOptions": {"settings": {"inTabOrder": False}}}}
html_js_files = [("rotlab/rotlab-maths.js", {"defer": "defer"})]

# The build runs each lecture notebook in a kernel (myst-nb, nbclient): with CurveZMQ keys
# from the kernel manager (ipykernel declares support), as `make lab` does; without them
# every kernel warns "Kernel is running over TCP without encryption" in the build's output.
# nbclient's kernel manager takes no configuration from here: its class default is set.
import zmq  # noqa: E402
from jupyter_client.manager import KernelManager  # noqa: E402

if zmq.has("curve"):          # a pyzmq without CurveZMQ: the kernels run as before (and warn)
    KernelManager.transport_encryption.default_value = "auto"

REPO = os.environ.get("ROTLAB_SITE_REPO", "rotlab/rotlab")
BRANCH = os.environ.get("ROTLAB_SITE_BRANCH", "main")

html_theme = "sphinx_book_theme"
html_title = "rotlab"
html_static_path = [os.environ.get("ROTLAB_SITE_STATIC", "_static")]
html_theme_options = {
    "repository_url": f"https://github.com/{REPO}",
    "repository_branch": BRANCH,
    "launch_buttons": {
        "binderhub_url": "https://mybinder.org",
        "colab_url": "https://colab.research.google.com",
        "notebook_interface": "jupyterlab",
    },
    "use_download_button": True,
    "use_repository_button": True,
    "use_fullscreen_button": False,
    "show_toc_level": 2,
}
html_copy_source = True
html_sourcelink_suffix = ""
html_last_updated_fmt = None
html_css_files = ["rotlab-site.css"]
# The theme's light mode by default (without it, the theme logs "Got invalid theme mode"
# as an error on a first visit).
html_context = {"default_mode": "light"}
html_favicon = "favicon.svg"
