"""The Zero to JupyterHub configuration (hub/z2jh), checked offline: there is no Kubernetes here.

* ``config.yaml`` parses and validates against the chart's values schema (``values.schema.json``: the
  chart ``jupyterhub`` 4.4.0's own, vendored because no package registry has it; see
  ``hub/z2jh/update_schema.py``), and every key it sets is one the schema names (or sits under a key whose
  schema takes any key, such as ``hub.config``);
* its ``hub.extraConfig`` Python compiles, and run against stand-ins gives each learner the Unix id that
  ``rotlab_hub.exchange.hashed_uid`` expects and each role its config folder;
* ``python3 -m rotlab_hub image`` makes a repo2docker folder without the solutions, whose paths are the
  ones config.yaml mounts and points at;
* the exchange's owner check works with hashed ids (a pod's passwd knows no learner).
"""

from __future__ import annotations

import json
import os
import re
import sys
import types
from pathlib import Path

import jsonschema
import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
Z2JH = ROOT / "hub" / "z2jh"
sys.path.insert(0, str(ROOT / "hub"))


@pytest.fixture(scope="module")
def config():
    return yaml.safe_load((Z2JH / "config.yaml").read_text())


@pytest.fixture(scope="module")
def schema():
    return json.loads((Z2JH / "values.schema.json").read_text())


def _without_required(schema):
    """helm validates the chart's values.yaml defaults merged with config.yaml, and the defaults hold every key
    the schema requires (imagePullSecrets, hub.image, ...): this file alone is checked with no key required."""
    if isinstance(schema, dict):
        return {k: _without_required(v) for k, v in schema.items() if k != "required"}
    if isinstance(schema, list):
        return [_without_required(v) for v in schema]
    return schema


def _validate(config, schema):
    jsonschema.validate(config, _without_required(schema), cls=jsonschema.Draft7Validator)


def test_config_validates_against_the_charts_values_schema(config, schema):
    assert schema["x-chart-version"] == "4.4.0" and "zero-to-jupyterhub-k8s" in schema["$comment"]
    jsonschema.Draft7Validator.check_schema(schema)
    _validate(config, schema)
    with pytest.raises(jsonschema.ValidationError):  # types are checked too
        _validate({**config, "cull": {**config["cull"], "timeout": "an hour"}}, schema)


def _unknown_keys(value, schema, path=""):
    """Keys of value that the schema names nowhere (under an open mapping anything goes)."""
    if not isinstance(value, dict) or not isinstance(schema, dict):
        return []
    props = schema.get("properties", {})
    extra = schema.get("additionalProperties", True)
    out = []
    for key, sub in value.items():
        where = f"{path}.{key}" if path else key
        patterns = [v for pattern, v in schema.get("patternProperties", {}).items() if re.search(pattern, key)]
        if key in props:
            out += _unknown_keys(sub, props[key], where)
        elif patterns:
            out += _unknown_keys(sub, patterns[0], where)
        elif extra is False:
            out.append(where)
        elif isinstance(extra, dict):
            out += _unknown_keys(sub, extra, where)
    return out


def test_every_key_is_one_the_schema_names(config, schema):
    assert _unknown_keys(config, schema) == []
    # the check has teeth: a misspelt key is found, by both checks
    broken = {**config, "singleuser": {**config["singleuser"], "memroy": {"limit": "1G"}}}
    assert _unknown_keys(broken, schema) == ["singleuser.memroy"]
    with pytest.raises(jsonschema.ValidationError):
        _validate(broken, schema)


def test_limits_culling_and_threads(config):
    single = config["singleuser"]
    from rotlab_hub.config import THREAD_VARS, parse_bytes

    assert {v: single["extraEnv"][v] for v in THREAD_VARS} == {v: "1" for v in THREAD_VARS}
    assert parse_bytes(single["memory"]["guarantee"]) < parse_bytes(single["memory"]["limit"]) <= 2 << 30
    assert config["cull"]["enabled"] and config["cull"]["timeout"] == 3600
    assert config["hub"]["config"]["Authenticator"]["admin_users"] == []


class _Group:
    def __init__(self, name):
        self.name = name


def _spawner(name, groups=(), others=()):
    orm_user = type("OrmUser", (), {})
    users = [types.SimpleNamespace(name=n) for n in (name, *others)]
    query = types.SimpleNamespace(all=lambda: users)
    db = types.SimpleNamespace(query=lambda cls: query)
    user = types.SimpleNamespace(name=name, groups=[_Group(g) for g in groups], orm_user=orm_user())
    return types.SimpleNamespace(user=user, db=db, environment={}, uid=None, gid=None, fs_gid=None)


def _hook(config):
    c = types.SimpleNamespace(KubeSpawner=types.SimpleNamespace())
    code = config["hub"]["extraConfig"]["rotlab.py"]
    namespace = {"c": c}
    exec(compile(code, "hub.extraConfig.rotlab.py", "exec"), namespace)
    return c.KubeSpawner.pre_spawn_hook, namespace


def test_extra_config_gives_each_learner_the_exchanges_uid_and_each_role_its_config(config):
    from rotlab_hub.exchange import hashed_uid
    from rotlab_hub.deploy import IMAGE_REPO_DIR

    hook, namespace = _hook(config)
    for name in ("ada", "grace", "alan.turing", "x" * 60):
        assert namespace["hashed_uid"](name) == hashed_uid(name)
    learner = _spawner("ada", others=["grace"])
    hook(learner)
    assert learner.uid == learner.gid == learner.fs_gid == hashed_uid("ada")
    assert learner.environment["JUPYTER_CONFIG_PATH"] == f"{IMAGE_REPO_DIR}/etc/student"
    assert learner.environment["ROTLAB_HUB_HASHED_UIDS"] == "1"
    teacher = _spawner("prof", groups=["instructors"])
    hook(teacher)
    assert teacher.environment["JUPYTER_CONFIG_PATH"] == f"{IMAGE_REPO_DIR}/etc/instructor"


def test_extra_config_refuses_two_names_with_one_uid(config, monkeypatch):
    hook, namespace = _hook(config)
    monkeypatch.setitem(namespace, "hashed_uid", lambda name: 123)
    with pytest.raises(RuntimeError, match="one Unix id"):
        hook(_spawner("ada", others=["grace"]))


def test_image_folder_has_the_course_without_solutions(config, tmp_path):
    from rotlab_hub import deploy

    ctx = deploy.image_context(tmp_path / "image")
    assert not (ctx / "solutions").exists() and not (ctx / "tests").exists() and not (ctx / ".git").exists()
    assert not [p for p in ctx.rglob("*.ipynb") if "BEGIN SOLUTION" in p.read_text(encoding="utf-8")]
    assert sorted(p.name for p in (ctx / "notebooks").glob("*.ipynb")) == sorted(
        p.name for p in (ROOT / "notebooks").glob("*.ipynb"))
    reqs = [l.strip() for l in (ctx / "binder" / "requirements.txt").read_text().splitlines()
            if l.strip() and not l.startswith("#")]
    assert "." in reqs and "./hub" in reqs and "-e ." not in reqs and any(r.startswith("nbgrader") for r in reqs)
    single = config["singleuser"]
    assert single["extraEnv"]["ROTLAB_HUB_NOTEBOOKS"] == f"{deploy.IMAGE_REPO_DIR}/notebooks"
    assert [m["mountPath"] for m in single["storage"]["extraVolumeMounts"]] == [deploy.IMAGE_EXCHANGE]
    student = (ctx / "etc" / "student" / "nbgrader_config.py").read_text()
    instructor = (ctx / "etc" / "instructor" / "nbgrader_config.py").read_text()
    assert f"c.Exchange.root = {deploy.IMAGE_EXCHANGE!r}" in student and "PrivateSubmit" in student
    assert "OwnerCheckedCollect" in instructor
    assert json.loads((ctx / "etc" / "student" / "jupyter_server_config.json").read_text())["ServerApp"][
        "jpserver_extensions"]["nbgrader.server_extensions.formgrader"] is False
    for py in (student, instructor):
        compile(py, "nbgrader_config.py", "exec")


def test_owner_check_with_hashed_uids(monkeypatch, tmp_path):
    from rotlab_hub import exchange

    monkeypatch.setenv("ROTLAB_HUB_HASHED_UIDS", "1")
    me = os.getuid()
    monkeypatch.setattr(exchange, "hashed_uid", lambda name: me if name == "ada" else me + 1)
    assert exchange.uid_of("ada") == me and exchange.uid_of("grace") == me + 1
    path = tmp_path / "sub"
    path.mkdir()
    assert exchange._owner(str(path)) == f"uid {me}"


def test_exchange_volume_claim_is_read_write_many():
    (pvc,) = list(yaml.safe_load_all((Z2JH / "exchange-pvc.yaml").read_text()))
    assert pvc["kind"] == "PersistentVolumeClaim" and pvc["spec"]["accessModes"] == ["ReadWriteMany"]
    config = yaml.safe_load((Z2JH / "config.yaml").read_text())
    (volume,) = config["singleuser"]["storage"]["extraVolumes"]
    assert volume["persistentVolumeClaim"]["claimName"] == pvc["metadata"]["name"]
