"""The Zero to JupyterHub configuration (hub/z2jh), checked offline: there is no Kubernetes here.

* ``config.yaml`` parses and validates against the chart's values schema (``values.schema.json``: the
  chart ``jupyterhub`` 4.4.0's own, vendored because no package registry has it; see
  ``hub/z2jh/update_schema.py``), and every key it sets is one the schema names (or sits under a key whose
  schema takes any key, such as ``hub.config``);
* its ``hub.extraConfig`` Python compiles, and run against stand-ins gives each learner the Unix id that
  ``rotlab_hub.exchange.hashed_uid`` expects and each role its config folder;
* ``python3 -m rotlab_hub image`` makes a repo2docker folder without the solutions, whose paths are the
  ones config.yaml mounts and points at;
* the exchange's owner check works with hashed ids (a pod's passwd knows no learner);
* the promises of the one-server hub, as configuration: the exchange on a volume whose files keep their
  owners under each learner's own fsGroup (an NFS PersistentVolume), a home volume, ephemeral storage,
  processes (the kubelet's ``podPidsLimit``: kubelet-config.yaml), privileges and egress per learner pod,
  and the grader Job's limits and security context. Only their values are checked here: whether a cluster
  enforces them (its storage class, its kubelet, its network plugin) is the cluster's.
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


def _kubernetes(name):
    return list(yaml.safe_load_all((Z2JH / name).read_text()))


def test_the_exchange_volume_keeps_its_owners_under_each_learners_fsgroup(config):
    """Each learner's pod has fsGroup = that learner's group (the hook), and the kubelet gives every file of a
    volume whose ownership it manages to the pod's fsGroup: the exchange must be a volume it does not manage (an
    in-tree NFS PersistentVolume, bound by name, not one a storage class provisions), or submissions would pass to
    the group of whichever learner's pod started last."""
    hook, _ = _hook(config)
    pods = [_spawner(name) for name in ("ada", "grace")]
    for pod in pods:
        hook(pod)
    assert pods[0].fs_gid != pods[1].fs_gid  # a group per learner: what makes fsGroup dangerous on a shared volume
    pv, pvc = _kubernetes("exchange-pvc.yaml")
    assert (pv["kind"], pvc["kind"]) == ("PersistentVolume", "PersistentVolumeClaim")
    sources = set(pv["spec"]) & {"nfs", "csi", "hostPath", "local", "cephfs", "azureFile", "glusterfs", "iscsi", "rbd"}
    assert sources == {"nfs"}, sources
    assert pv["spec"]["storageClassName"] == pvc["spec"]["storageClassName"] == ""  # no provisioner
    assert pvc["spec"]["volumeName"] == pv["metadata"]["name"]
    assert pv["spec"]["accessModes"] == pvc["spec"]["accessModes"] == ["ReadWriteMany"]
    assert pv["spec"]["persistentVolumeReclaimPolicy"] == "Retain"  # the class's submissions outlive the claim
    assert {"nosuid", "nodev"} <= set(pv["spec"]["mountOptions"])
    (volume,) = config["singleuser"]["storage"]["extraVolumes"]
    assert volume["persistentVolumeClaim"]["claimName"] == pvc["metadata"]["name"]


def test_learner_pods_keep_the_one_server_hubs_limits(config):
    """The promises of hub/ on one server, as the chart's values (checked against its schema above) and the
    kubelet's config: a home of the one-server disk's size, ephemeral storage as the private /tmp, the processes
    of the pids cgroup, no privilege escalation, no egress to the cloud's metadata or the private network."""
    from rotlab_hub.config import DEFAULTS, parse_bytes

    single = config["singleuser"]
    assert single["storage"]["type"] == "dynamic"  # a volume per learner
    assert parse_bytes(single["storage"]["capacity"]) == parse_bytes(DEFAULTS["user_disk_limit"])
    ephemeral = {k: parse_bytes(v["ephemeral-storage"]) for k, v in single["extraResource"].items()}
    assert ephemeral["guarantees"] <= ephemeral["limits"] == parse_bytes(DEFAULTS["user_tmp_size"])
    assert parse_bytes(single["memory"]["limit"]) <= parse_bytes(DEFAULTS["user_mem_limit"])
    assert float(single["cpu"]["limit"]) <= DEFAULTS["user_cpu_limit"]
    (kubelet,) = _kubernetes("kubelet-config.yaml")
    assert (kubelet["apiVersion"], kubelet["kind"]) == ("kubelet.config.k8s.io/v1beta1", "KubeletConfiguration")
    assert kubelet["podPidsLimit"] == DEFAULTS["user_tasks_limit"]
    assert single["allowPrivilegeEscalation"] is False and single["cloudMetadata"]["blockWithIptables"] is True
    policy = single["networkPolicy"]
    assert policy["enabled"] is True and not policy.get("egress")  # no rule of our own that widens it
    rules = policy["egressAllowRules"]
    assert rules["cloudMetadataServer"] is False and rules["privateIPs"] is False
    assert rules["nonPrivateIPs"] is True  # the internet (pip) stays open: say so in the README, not by accident


def _quantity(text) -> float:
    """A Kubernetes quantity ("2", "500m", "6Gi") as a number (bytes or CPUs)."""
    from rotlab_hub.config import parse_bytes

    text = str(text)
    return int(text[:-1]) / 1000 if text.endswith("m") else parse_bytes(text)


def test_the_grader_job_is_limited_and_runs_without_privileges():
    """hub/z2jh/grader-job.yaml's pod: limits on CPU, memory and ephemeral storage (its /tmp within the last),
    requests within the limits, a non-root user in a user namespace of its own, no privilege to gain, nothing of
    the node's (network, processes, files), a deadline, no retries; its NetworkPolicy lets nothing in or out."""
    job, policy = _kubernetes("grader-job.yaml")
    assert (job["apiVersion"], job["kind"]) == ("batch/v1", "Job")
    spec = job["spec"]
    assert spec["backoffLimit"] == 0 and 0 < spec["activeDeadlineSeconds"] <= 4 * 3600
    pod = spec["template"]["spec"]
    (container,) = pod["containers"]
    resources = container["resources"]
    assert set(resources["limits"]) == {"cpu", "memory", "ephemeral-storage"}
    for key, value in resources["requests"].items():
        assert _quantity(value) <= _quantity(resources["limits"][key]), key
    (tmp,) = [v for v in pod["volumes"] if "emptyDir" in v]
    assert _quantity(tmp["emptyDir"]["sizeLimit"]) <= _quantity(resources["limits"]["ephemeral-storage"])
    assert {next(k for k in v if k != "name") for v in pod["volumes"]} == {"persistentVolumeClaim", "emptyDir"}
    security = pod["securityContext"]
    assert security["runAsNonRoot"] is True and security["runAsUser"] != 0 and security["runAsGroup"] != 0
    assert pod["hostUsers"] is False and not any(pod.get(k) for k in ("hostNetwork", "hostPID", "hostIPC"))
    assert pod["automountServiceAccountToken"] is False and pod["enableServiceLinks"] is False
    box = container["securityContext"]
    assert box["allowPrivilegeEscalation"] is False and box["readOnlyRootFilesystem"] is True
    assert box["capabilities"]["drop"] == ["ALL"] and not box["capabilities"].get("add")
    assert "privileged" not in box or box["privileged"] is False
    assert policy["spec"]["podSelector"]["matchLabels"] == spec["template"]["metadata"]["labels"]
    assert policy["spec"]["policyTypes"] == ["Ingress", "Egress"]
    assert "ingress" not in policy["spec"] and "egress" not in policy["spec"]


def test_every_manifest_here_names_its_kind():
    for path in sorted(Z2JH.glob("*.yaml")):
        if path.name == "config.yaml":
            continue
        for doc in yaml.safe_load_all(path.read_text()):
            assert doc["apiVersion"] and doc["kind"], path
            assert doc["kind"] == "KubeletConfiguration" or doc["metadata"]["name"], path
