# rotlab past one machine: Zero to JupyterHub, the Helm chart `jupyterhub` 4.4.0 (JupyterHub 5.5).
# README, "For instructors" > "Past one machine" gives the steps. NOT RUN: there was no Kubernetes
# cluster where this was written; tests/test_hub_z2jh.py checks offline that this file parses, that it
# validates against the chart's values schema (values.schema.json beside it), and that its Python parts
# compile and agree with rotlab_hub. Replace every REPLACE-ME.
#
# The same class as hub/ on one server, with a pod per learner in place of a Unix user:
# * the image: built by repo2docker from `python3 -m rotlab_hub image DIR` (the repository's binder/,
#   without solutions/ and tests/, plus nbgrader and rotlab_hub; repo at /srv/rotlab);
# * each learner's server runs under a Unix id of its own (hashed from the hub name, as
#   rotlab_hub.exchange.hashed_uid computes it), with a home volume of its own;
# * nbgrader's exchange is one ReadWriteMany volume (NFS) mounted in every pod, root-owned,
#   mode 1777; rotlab_hub.exchange's plugins keep each submission to its learner and the instructor and
#   refuse one filed under another's name (by the file's owner id, which a learner cannot forge). Each
#   pod's fsGroup is its learner's own group: the kubelet must not apply it to the exchange (it would
#   give every file in it to the group of whichever learner's pod started last), and it applies it to
#   no NFS volume (hub/z2jh/exchange-pvc.yaml: an NFS PersistentVolume, not a provisioned class);
# * limits per learner: memory and CPU below, ephemeral storage (1 GiB), a home volume of 1 GiB,
#   processes per pod (the kubelet's podPidsLimit: hub/z2jh/kubelet-config.yaml), egress to neither the
#   cloud's metadata server nor the cluster's private addresses. Not limited: what one learner puts in
#   the shared exchange volume (only the file server's quota per Unix id would do that; collect's own
#   bounds on a submission's size, files and depth hold, rotlab_hub.exchange);
# * the instructor (group `instructors`) gets the formgrader; learners do not;
# * memory: guarantee from the measured use per learner (benchmarks/bench_hub.py, README), limit 1 GiB;
#   one BLAS / OpenMP thread per kernel; idle servers culled after an hour.

hub:
  config:
    JupyterHub:
      # Your institution's login (OAuth2 / OpenID Connect); any authenticator in the chart's hub image works.
      authenticator_class: generic-oauth
      load_groups:
        instructors:
          users: [REPLACE-ME-instructor]
    GenericOAuthenticator:
      client_id: REPLACE-ME
      client_secret: REPLACE-ME
      oauth_callback_url: https://REPLACE-ME.example.org/hub/oauth_callback
      authorize_url: https://REPLACE-ME-idp.example.org/authorize
      token_url: https://REPLACE-ME-idp.example.org/token
      userdata_url: https://REPLACE-ME-idp.example.org/userinfo
      username_claim: preferred_username
      scope: [openid, profile]
    Authenticator:
      # The class list (or allow_all / allowed_groups, per your identity provider). Nobody is a hub admin:
      # an admin could open the learners' servers; the formgrader needs no admin rights.
      allowed_users: [REPLACE-ME-instructor, REPLACE-ME-student1, REPLACE-ME-student2]
      admin_users: []
  concurrentSpawnLimit: 64
  extraConfig:
    rotlab.py: |
      # Each learner's server under a Unix id (and group) of its own, so that the shared exchange volume's
      # file modes keep submissions apart; the role's Jupyter config folder (the image's /srv/rotlab/etc).
      import hashlib

      UID_BASE, UID_SPAN = 200_000, 1_000_000  # as rotlab_hub.exchange.hashed_uid

      def hashed_uid(name):
          return UID_BASE + int.from_bytes(hashlib.sha256(name.encode()).digest()[:8], "big") % UID_SPAN

      def rotlab_pre_spawn_hook(spawner):
          name = spawner.user.name
          uid = hashed_uid(name)
          clash = [u.name for u in spawner.db.query(type(spawner.user.orm_user)).all()
                   if u.name != name and hashed_uid(u.name) == uid]
          if clash:
              raise RuntimeError(f"{name} and {clash[0]} hash to one Unix id: rename one of them")
          spawner.uid = spawner.gid = spawner.fs_gid = uid
          role = "instructor" if any(g.name == "instructors" for g in spawner.user.groups) else "student"
          spawner.environment.update({
              "JUPYTER_CONFIG_PATH": f"/srv/rotlab/etc/{role}",
              "ROTLAB_HUB_HASHED_UIDS": "1",
              "HOME": "/home/jovyan",
              "USER": name,
          })

      c.KubeSpawner.pre_spawn_hook = rotlab_pre_spawn_hook

singleuser:
  image:
    name: REPLACE-ME.example.org/rotlab/rotlab-hub-course
    tag: "0.1.0"
  # rotlab_hub.singleuser copies the lecture notebooks to ~/notebooks on the first start, then becomes
  # jupyterhub-singleuser.
  cmd: [python, -m, rotlab_hub.singleuser]
  defaultUrl: /lab/tree/notebooks
  extraEnv:
    ROTLAB_HUB_NOTEBOOKS: /srv/rotlab/notebooks
    OMP_NUM_THREADS: "1"
    OPENBLAS_NUM_THREADS: "1"
    MKL_NUM_THREADS: "1"
  memory:
    # benchmarks/bench_hub.py on one server: 231-233 MiB PSS per learner (median, server + one kernel that
    # ran lecture notebook 3; README). Guarantee that, rounded up; limit 1 GiB (room for a second kernel,
    # an exercise beside a lecture). Measured without containers: check `kubectl top pods` in your cluster.
    guarantee: 256M
    limit: 1G
  cpu:
    guarantee: 0.05
    limit: 1
  # What a learner may write outside their home volume (the container's own layer, its /tmp, logs): over
  # the limit the kubelet evicts the learner's pod, nobody else's (on one server: the private 1 GiB /tmp).
  extraResource:
    guarantees:
      ephemeral-storage: 256Mi
    limits:
      ephemeral-storage: 1Gi
  # No privilege to gain inside the pod (no setuid root), and (below) no way to the cloud's metadata
  # server nor to the cluster's private network; DNS and the internet (pip, the course's data) stay open.
  allowPrivilegeEscalation: false
  cloudMetadata:
    blockWithIptables: true
  networkPolicy:
    enabled: true
    egressAllowRules:
      cloudMetadataServer: false
      privateIPs: false
      nonPrivateIPs: true
      dnsPortsPrivateIPs: true
      dnsPortsKubeSystemNamespace: true
      dnsPortsCloudMetadataServer: true
  # Processes per pod: a node setting (the kubelet's podPidsLimit, hub/z2jh/kubelet-config.yaml), which a
  # chart cannot set. The learner's Unix id and group (fsGroup) come from hub.extraConfig above.
  startTimeout: 300
  storage:
    # A volume per learner, their home, of 1 GiB as on one server (rotlab_hub.disks): a hard limit on a
    # block-backed storage class (a cloud disk, Ceph RBD); many NFS provisioners do not enforce it.
    type: dynamic
    capacity: 1Gi
    homeMountPath: /home/jovyan
    extraVolumes:
      - name: nbgrader-exchange
        persistentVolumeClaim:
          claimName: rotlab-nbgrader-exchange  # hub/z2jh/exchange-pvc.yaml
    extraVolumeMounts:
      - name: nbgrader-exchange
        mountPath: /srv/nbgrader/exchange

cull:
  enabled: true
  timeout: 3600
  every: 300
  concurrency: 10

scheduling:
  userScheduler:
    enabled: true
  podPriority:
    enabled: true
  userPlaceholder:
    enabled: true
    replicas: 4

prePuller:
  hook:
    enabled: true
