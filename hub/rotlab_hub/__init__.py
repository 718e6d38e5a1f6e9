"""rotlab on a JupyterHub for a class on one server (README, "A class on one server").

* ``rotlab_hub.deploy``: install the hub (``python -m rotlab_hub install``), add users, start it,
  or try it with demo users (``make hub``);
* ``rotlab_hub.config``: the JupyterHub configuration, read by ``jupyterhub_config.py``;
* ``rotlab_hub.exchange``: nbgrader exchange plugins that keep each submission private to its
  learner and the instructor, and refuse a submission filed under another learner's name;
* ``rotlab_hub.singleuser``: what each user's server runs (their copy of the lecture notebooks,
  then ``jupyterhub-singleuser``);
* ``rotlab_hub.client``: a simulated learner (REST API and kernel websockets), for the tests
  and ``benchmarks/bench_hub.py``.
"""
