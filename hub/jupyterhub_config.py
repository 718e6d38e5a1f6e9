# The rotlab class hub's JupyterHub configuration (README, "A class on one server").
# `python -m rotlab_hub install` copies this file to PREFIX/etc/ and writes PREFIX/etc/hub.json
# beside it (paths, the instructor, the learners, the memory limit, idle culling): change those
# there, or add your own settings below the configure() call (they win).
import os
from pathlib import Path

from rotlab_hub.config import configure, load_settings

c = get_config()  # noqa: F821 (JupyterHub provides it)
configure(c, load_settings(os.environ.get("ROTLAB_HUB_SETTINGS") or Path(__file__).with_name("hub.json")))
