"""Sphinx configuration of the course website (``make site``; tools/build_site.py).

Sphinx + myst-nb + sphinx-book-theme: they build offline from PyPI packages alone.
tools/build_site.py copies the notebooks into the source folder, runs Sphinx with this
configuration and then post-processes the pages (the 3D scenes' shared code, the lookup
tables of the one-control explorers, the run links).
Nothing on a page comes from outside the site: MathJax, require.js and the Jupyter
widget manager are vendored from npm (site/package.json) into ``_static/vendor``.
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
# require.js, the paths of anywidget's front end and of the manager's modules
# (rotlab-widgets.js), then the widget manager: all vendored. data-jupyter-widgets-cdn
# replaces the manager's fallback for a widget module it does not know (jsDelivr) with a
# folder that does not exist on the site: such a module fails on the site's own server
# (tests/test_site.py sees the 404) instead of coming from a CDN.
nb_ipywidgets_js = {
    "vendor/require.min.js": {},
    "rotlab/rotlab-widgets.js": {},
    "vendor/html-manager/embed-amd.js": {"data-jupyter-widgets-cdn": "_static/vendor/missing/"},
}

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
