# Stage workers: one Deployment per Celery queue (services/queue.py), each scaled
# by KEDA on its queue's Redis list length (autoscaling.yaml). The fitting stages run on GPU
# nodes (JAX with CUDA, image delta:gpu, one GPU per pod); the export runs on CPU nodes.
# Stopping a worker is a warm shutdown: it finishes its running stage first, so the grace
# period exceeds DELTA_STAGE_TIME_LIMIT_S (config.yaml); a pod lost outright has its stage
# delivered again after DELTA_VISIBILITY_TIMEOUT_S.
# Liveness: the worker's Celery node answers a ping through the broker.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: delta-worker-stage1
  labels: {app.kubernetes.io/name: delta-worker-stage1, app.kubernetes.io/component: worker}
spec:
  # no replicas: KEDA owns the count
  selector:
    matchLabels: {app.kubernetes.io/name: delta-worker-stage1}
  template:
    metadata:
      labels: {app.kubernetes.io/name: delta-worker-stage1, app.kubernetes.io/component: worker}
    spec:
      terminationGracePeriodSeconds: 3660
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      nodeSelector: {nvidia.com/gpu.present: "true"}
      tolerations:
        - {key: nvidia.com/gpu, operator: Exists, effect: NoSchedule}
      containers:
        - name: worker
          image: delta:gpu
          imagePullPolicy: IfNotPresent
          command: ["delta", "worker"]
          envFrom:
            - configMapRef: {name: delta-config}
            - configMapRef: {name: delta-worker-config}
            - secretRef: {name: delta-secrets}
          env:
            - {name: DELTA_QUEUES, value: '["stage1"]'}
          livenessProbe:
            exec:
              command: ["python", "-c", "import socket, sys; from services.queue import create_celery; sys.exit(not create_celery().control.ping(destination=['celery@' + socket.gethostname()], timeout=5))"]
            initialDelaySeconds: 60
            periodSeconds: 60
            timeoutSeconds: 30
            failureThreshold: 3
          resources:
            requests: {cpu: "2", memory: 6Gi}
            limits: {memory: 12Gi, nvidia.com/gpu: 1}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: jax-cache, mountPath: /data/jax-cache}
            - {name: work, mountPath: /tmp}
      volumes:
        - name: jax-cache
          emptyDir: {sizeLimit: 2Gi}
        - name: work
          # a stage's recording and work files
          emptyDir: {sizeLimit: 20Gi}
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: delta-worker-stage2
  labels: {app.kubernetes.io/name: delta-worker-stage2, app.kubernetes.io/component: worker}
spec:
  # no replicas: KEDA owns the count
  selector:
    matchLabels: {app.kubernetes.io/name: delta-worker-stage2}
  template:
    metadata:
      labels: {app.kubernetes.io/name: delta-worker-stage2, app.kubernetes.io/component: worker}
    spec:
      terminationGracePeriodSeconds: 3660
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      nodeSelector: {nvidia.com/gpu.present: "true"}
      tolerations:
        - {key: nvidia.com/gpu, operator: Exists, effect: NoSchedule}
      containers:
        - name: worker
          image: delta:gpu
          imagePullPolicy: IfNotPresent
          command: ["delta", "worker"]
          envFrom:
            - configMapRef: {name: delta-config}
            - configMapRef: {name: delta-worker-config}
            - secretRef: {name: delta-secrets}
          env:
            - {name: DELTA_QUEUES, value: '["stage2"]'}
          livenessProbe:
            exec:
              command: ["python", "-c", "import socket, sys; from services.queue import create_celery; sys.exit(not create_celery().control.ping(destination=['celery@' + socket.gethostname()], timeout=5))"]
            initialDelaySeconds: 60
            periodSeconds: 60
            timeoutSeconds: 30
            failureThreshold: 3
          resources:
            requests: {cpu: "2", memory: 6Gi}
            limits: {memory: 12Gi, nvidia.com/gpu: 1}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: jax-cache, mountPath: /data/jax-cache}
            - {name: work, mountPath: /tmp}
      volumes:
        - name: jax-cache
          emptyDir: {sizeLimit: 2Gi}
        - name: work
          # a stage's recording and work files
          emptyDir: {sizeLimit: 20Gi}
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: delta-worker-stage3
  labels: {app.kubernetes.io/name: delta-worker-stage3, app.kubernetes.io/component: worker}
spec:
  # no replicas: KEDA owns the count
  selector:
    matchLabels: {app.kubernetes.io/name: delta-worker-stage3}
  template:
    metadata:
      labels: {app.kubernetes.io/name: delta-worker-stage3, app.kubernetes.io/component: worker}
    spec:
      terminationGracePeriodSeconds: 3660
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      nodeSelector: {nvidia.com/gpu.present: "true"}
      tolerations:
        - {key: nvidia.com/gpu, operator: Exists, effect: NoSchedule}
      containers:
        - name: worker
          image: delta:gpu
          imagePullPolicy: IfNotPresent
          command: ["delta", "worker"]
          envFrom:
            - configMapRef: {name: delta-config}
            - configMapRef: {name: delta-worker-config}
            - secretRef: {name: delta-secrets}
          env:
            - {name: DELTA_QUEUES, value: '["stage3"]'}
          livenessProbe:
            exec:
              command: ["python", "-c", "import socket, sys; from services.queue import create_celery; sys.exit(not create_celery().control.ping(destination=['celery@' + socket.gethostname()], timeout=5))"]
            initialDelaySeconds: 60
            periodSeconds: 60
            timeoutSeconds: 30
            failureThreshold: 3
          resources:
            requests: {cpu: "2", memory: 6Gi}
            limits: {memory: 12Gi, nvidia.com/gpu: 1}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: jax-cache, mountPath: /data/jax-cache}
            - {name: work, mountPath: /tmp}
      volumes:
        - name: jax-cache
          emptyDir: {sizeLimit: 2Gi}
        - name: work
          # a stage's recording and work files
          emptyDir: {sizeLimit: 20Gi}
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: delta-worker-export
  labels: {app.kubernetes.io/name: delta-worker-export, app.kubernetes.io/component: worker}
spec:
  # no replicas: KEDA owns the count
  selector:
    matchLabels: {app.kubernetes.io/name: delta-worker-export}
  template:
    metadata:
      labels: {app.kubernetes.io/name: delta-worker-export, app.kubernetes.io/component: worker}
    spec:
      terminationGracePeriodSeconds: 3660
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      containers:
        - name: worker
          image: delta:cpu
          imagePullPolicy: IfNotPresent
          command: ["delta", "worker"]
          envFrom:
            - configMapRef: {name: delta-config}
            - configMapRef: {name: delta-worker-config}
            - secretRef: {name: delta-secrets}
          env:
            - {name: DELTA_QUEUES, value: '["export"]'}
          livenessProbe:
            exec:
              command: ["python", "-c", "import socket, sys; from services.queue import create_celery; sys.exit(not create_celery().control.ping(destination=['celery@' + socket.gethostname()], timeout=5))"]
            initialDelaySeconds: 60
            periodSeconds: 60
            timeoutSeconds: 30
            failureThreshold: 3
          resources:
            requests: {cpu: "1", memory: 2Gi}
            limits: {memory: 4Gi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: jax-cache, mountPath: /data/jax-cache}
            - {name: work, mountPath: /tmp}
      volumes:
        - name: jax-cache
          emptyDir: {sizeLimit: 2Gi}
        - name: work
          # a stage's recording and work files
          emptyDir: {sizeLimit: 20Gi}
---
# Celery beat: sends the periodic retention task (DELTA_RETENTION_INTERVAL_S) to the export
# queue. Exactly one may run: one replica, replaced by Recreate (never two at once).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: delta-beat
  labels: {app.kubernetes.io/name: delta-beat, app.kubernetes.io/component: beat}
spec:
  replicas: 1
  strategy: {type: Recreate}
  selector:
    matchLabels: {app.kubernetes.io/name: delta-beat}
  template:
    metadata:
      labels: {app.kubernetes.io/name: delta-beat, app.kubernetes.io/component: beat}
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      containers:
        - name: beat
          image: delta:cpu
          imagePullPolicy: IfNotPresent
          command: ["delta", "beat"]
          envFrom:
            - configMapRef: {name: delta-config}
            - configMapRef: {name: delta-worker-config}
            - secretRef: {name: delta-secrets}
          env:
            # its schedule file, on a writable volume (beat needs no body-model files)
            - {name: DELTA_DATA_DIR, value: /var/lib/delta-beat}
          resources:
            requests: {cpu: 50m, memory: 256Mi}
            limits: {memory: 512Mi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: state, mountPath: /var/lib/delta-beat}
            - {name: tmp, mountPath: /tmp}
      volumes:
        - name: state
          emptyDir: {}
        - name: tmp
          emptyDir: {}
