# nbgrader's exchange for rotlab on Zero to JupyterHub (hub/z2jh/config.yaml mounts it in every user pod
# at /srv/nbgrader/exchange). It must be ReadWriteMany: every learner's pod and the instructor's write to
# it. Its root must be owned by root with mode 1777 (world-writable as nbgrader needs, sticky so nobody
# removes the course's folder): set that once on the file server.
#
# An NFS PersistentVolume, bound by name (storageClassName ""), not a volume from a provisioning class:
# each learner's pod has fsGroup = that learner's own group (config.yaml's hub.extraConfig), and the
# kubelet changes the group of every file in a volume it manages ownership for to the pod's fsGroup
# when the pod starts. On the exchange that would hand every submission to the group of whichever
# learner's pod started last (a submission is 0640/0770 in the instructor's group: then in theirs).
# The kubelet manages ownership of no NFS volume (the in-tree nfs plugin), so the files keep their
# owners and modes. With a CSI driver instead (CephFS, a cloud file share), use one whose CSIDriver has
# `fsGroupPolicy: None`. tests/test_hub_z2jh.py checks this file's shape.
# NOT RUN here (no cluster). kubectl apply --namespace NAMESPACE -f hub/z2jh/exchange-pvc.yaml
apiVersion: v1
kind: PersistentVolume
metadata:
  name: rotlab-nbgrader-exchange
spec:
  capacity:
    storage: 5Gi
  accessModes: [ReadWriteMany]
  persistentVolumeReclaimPolicy: Retain
  storageClassName: ""
  mountOptions: [nosuid, nodev]
  nfs:
    server: REPLACE-ME-nfs.example.org
    path: /exports/rotlab-exchange
---
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: rotlab-nbgrader-exchange
spec:
  accessModes: [ReadWriteMany]
  storageClassName: ""
  volumeName: rotlab-nbgrader-exchange
  resources:
    requests:
      storage: 5Gi
