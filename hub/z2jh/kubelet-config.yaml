# Processes (and threads) per pod on the class's nodes: the kubelet's podPidsLimit, a node setting that no
# Helm chart can make (on one server: the learner's pids cgroup, 256, rotlab_hub.limits). Give it to the
# kubelet of every node that runs learners' pods: merged into the kubelet's --config file, or as your
# cloud's node-pool kubelet settings (GKE: `podPidsLimit` in the node system config; EKS: the launch
# template's kubelet config; AKS: `podMaxPids`). NOT RUN here (no cluster): tests/test_hub_z2jh.py checks
# that it parses and matches the one-server limit.
apiVersion: kubelet.config.k8s.io/v1beta1
kind: KubeletConfiguration
podPidsLimit: 256
