# nbgrader's exchange for rotlab on Zero to JupyterHub (hub/z2jh/config.yaml mounts it in every user pod
# at /srv/nbgrader/exchange). It must be ReadWriteMany (NFS, CephFS, a cloud file share): every learner's
# pod and the instructor's write to it. Its root must be owned by root with mode 1777 (world-writable as
# nbgrader needs, sticky so nobody removes the course's folder): set that once on the file server.
# NOT RUN here (no cluster). kubectl apply --namespace NAMESPACE -f hub/z2jh/exchange-pvc.yaml
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: rotlab-nbgrader-exchange
spec:
  accessModes: [ReadWriteMany]
  storageClassName: REPLACE-ME-a-read-write-many-class
  resources:
    requests:
      storage: 5Gi
