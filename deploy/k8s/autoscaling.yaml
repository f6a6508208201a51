# KEDA scales each worker Deployment on the length of its queue's Redis list (a Celery
# queue on Redis is a list of that name; a stage being run is no longer in it). listLength is
# the number of waiting stages per pod; the stage workers for stages 2 and 3 scale to zero.
# Redis's address and password come from the Secret delta-secrets (REDIS_ADDRESS,
# REDIS_PASSWORD); databaseIndex is the database of DELTA_BROKER_URL.
apiVersion: keda.sh/v1alpha1
kind: TriggerAuthentication
metadata:
  name: delta-redis
spec:
  secretTargetRef:
    - {parameter: address, name: delta-secrets, key: REDIS_ADDRESS}
    - {parameter: password, name: delta-secrets, key: REDIS_PASSWORD}
---
apiVersion: keda.sh/v1alpha1
kind: ScaledObject
metadata:
  name: delta-worker-stage1
spec:
  scaleTargetRef: {name: delta-worker-stage1}
  minReplicaCount: 1
  maxReplicaCount: 8
  pollingInterval: 15
  cooldownPeriod: 600
  triggers:
    - type: redis
      metadata:
        listName: stage1
        listLength: "2"
        activationListLength: "0"
        databaseIndex: "0"
      authenticationRef: {name: delta-redis}
---
apiVersion: keda.sh/v1alpha1
kind: ScaledObject
metadata:
  name: delta-worker-stage2
spec:
  scaleTargetRef: {name: delta-worker-stage2}
  minReplicaCount: 0
  maxReplicaCount: 8
  pollingInterval: 15
  cooldownPeriod: 600
  triggers:
    - type: redis
      metadata:
        listName: stage2
        listLength: "2"
        activationListLength: "0"
        databaseIndex: "0"
      authenticationRef: {name: delta-redis}
---
apiVersion: keda.sh/v1alpha1
kind: ScaledObject
metadata:
  name: delta-worker-stage3
spec:
  scaleTargetRef: {name: delta-worker-stage3}
  minReplicaCount: 0
  maxReplicaCount: 8
  pollingInterval: 15
  cooldownPeriod: 600
  triggers:
    - type: redis
      metadata:
        listName: stage3
        listLength: "2"
        activationListLength: "0"
        databaseIndex: "0"
      authenticationRef: {name: delta-redis}
---
apiVersion: keda.sh/v1alpha1
kind: ScaledObject
metadata:
  name: delta-worker-export
spec:
  scaleTargetRef: {name: delta-worker-export}
  minReplicaCount: 1
  maxReplicaCount: 8
  pollingInterval: 15
  cooldownPeriod: 600
  triggers:
    - type: redis
      metadata:
        listName: export
        listLength: "10"
        activationListLength: "0"
        databaseIndex: "0"
      authenticationRef: {name: delta-redis}
