# Where autograde runs on Zero to JupyterHub: a Kubernetes Job per batch of submissions, never the
# instructor's own server. NOT RUN: there was no Kubernetes cluster where this was written;
# tests/test_sandbox.py checks offline that this file parses and keeps the settings below.
#
# Why not the instructor's pod: there the grader runs as the instructor, beside the instructor's home,
# token (JUPYTERHUB_API_TOKEN) and every course file. The Job's pod has none of them:
# * one volume only, `batch`: a copy of the course folder for this batch (nbgrader_config.py, source/,
#   gradebook.db, submitted/<the batch's students>/), made by the instructor with
#     python3 -m rotlab.grading autograde ASSIGNMENT --jobs 2   # inside the Job, below
#   and copied back (gradebook.db, autograded/, rotlab-grading/) when the Job has succeeded;
# * the image read-only (the same image as the learners', from `python3 -m rotlab_hub image`, which holds
#   bubblewrap (binder/apt.txt) and
#   no solutions/ and no hidden inputs), no service-account token, no egress (the NetworkPolicy below),
#   a non-root user, every capability dropped;
# * inside it, rotlab's grader starts each learner kernel in its bubblewrap sandbox as on one server
#   (rotlab.grading.sandbox; README, "For instructors"). bwrap needs user namespaces: the pod runs in a
#   user namespace of its own (`hostUsers: false`, Kubernetes 1.30+ with a runtime that supports it) and
#   with a seccomp profile that allows unshare(CLONE_NEWUSER) (the runtime's default profile refuses it;
#   `Unconfined` here, or your cluster's own profile that allows it). Where the cluster allows neither,
#   the pod itself is the only sandbox left: run one Job per submission with
#   `--GradeOutsideKernel.sandbox=off` and the batch volume holding that one submission (the
#   otter-grader way), and never reuse that volume's gradebook without checking it.
#
# values snippet for the chart (config.yaml): the instructor's server does not grade, so it needs no
# more than before; give the hub's service account the right to create Jobs in the namespace only if
# the instructor starts them from the hub (otherwise, `kubectl apply -f` by a cluster admin):
#   rbac:
#     create: true
#   hub:
#     extraConfig:
#       rotlab-grader: |
#         # nothing to set: autograde is this Job, not a process in a single-user server
apiVersion: batch/v1
kind: Job
metadata:
  name: rotlab-autograde-REPLACE-ME-assignment
  labels:
    app: rotlab-grader
spec:
  backoffLimit: 0
  activeDeadlineSeconds: 7200
  ttlSecondsAfterFinished: 86400
  template:
    metadata:
      labels:
        app: rotlab-grader
    spec:
      restartPolicy: Never
      automountServiceAccountToken: false
      enableServiceLinks: false
      hostUsers: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 1000
        runAsGroup: 1000
        fsGroup: 1000
        seccompProfile:
          type: Unconfined
      containers:
        - name: grader
          image: REPLACE-ME-the-learners-image:tag
          workingDir: /srv/batch/course
          command: ["python3", "-m", "rotlab.grading", "autograde", "REPLACE-ME-assignment", ".", "--jobs", "2"]
          env:
            - name: HOME
              value: /tmp/grader
          resources:
            requests: {cpu: "2", memory: 4Gi}
            limits: {cpu: "2", memory: 6Gi, ephemeral-storage: 2Gi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: [ALL]
          volumeMounts:
            - name: batch
              mountPath: /srv/batch
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: batch
          persistentVolumeClaim:
            claimName: REPLACE-ME-rotlab-grading-batch
        - name: tmp
          emptyDir:
            sizeLimit: 2Gi
---
# No traffic in or out of the grader's pods.
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: rotlab-grader-isolated
spec:
  podSelector:
    matchLabels:
      app: rotlab-grader
  policyTypes: [Ingress, Egress]
