# Voluntary disruptions (node drains, upgrades) take at most one pod of each at a time; a
# drained worker finishes its running stage first (its grace period, workers.yaml).
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: delta-gateway
spec:
  minAvailable: 1
  selector:
    matchLabels: {app.kubernetes.io/name: delta-gateway}
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: delta-worker-stage1
spec:
  maxUnavailable: 1
  selector:
    matchLabels: {app.kubernetes.io/name: delta-worker-stage1}
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: delta-worker-stage2
spec:
  maxUnavailable: 1
  selector:
    matchLabels: {app.kubernetes.io/name: delta-worker-stage2}
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: delta-worker-stage3
spec:
  maxUnavailable: 1
  selector:
    matchLabels: {app.kubernetes.io/name: delta-worker-stage3}
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: delta-worker-export
spec:
  maxUnavailable: 1
  selector:
    matchLabels: {app.kubernetes.io/name: delta-worker-export}
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: delta-beat
spec:
  maxUnavailable: 1
  selector:
    matchLabels: {app.kubernetes.io/name: delta-beat}
