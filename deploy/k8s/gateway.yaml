# The gateway: API, tus uploads and the dashboard on port 8000, behind a Service and an Ingress.
# Probes: /healthz (the process answers) for liveness, /readyz (database, broker and bucket
# reachable) for readiness. Partial tus uploads are spooled to /data/uploads, a volume all
# replicas share (ReadWriteMany), so that an upload may resume on any replica.
# Before a gateway pod starts, its init container upgrades the job database's schema to the
# head revision (delta db upgrade: replicas starting together wait on one lock, and the others
# find nothing to do), so a rollout of a new image migrates before the new code serves; the
# workers only check the schema.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: delta-gateway
  labels: {app.kubernetes.io/name: delta-gateway, app.kubernetes.io/component: gateway}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: delta-gateway}
  strategy:
    rollingUpdate: {maxUnavailable: 0, maxSurge: 1}
  template:
    metadata:
      labels: {app.kubernetes.io/name: delta-gateway, app.kubernetes.io/component: gateway}
      annotations: {prometheus.io/scrape: "true", prometheus.io/port: "8000",
                    prometheus.io/path: /metrics}
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      initContainers:
        - name: migrate
          image: delta:cpu
          imagePullPolicy: IfNotPresent
          command: ["delta", "db", "upgrade"]
          envFrom:
            - configMapRef: {name: delta-config}
            - secretRef: {name: delta-secrets}
          resources:
            requests: {cpu: 100m, memory: 256Mi}
            limits: {memory: 512Mi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
      containers:
        - name: gateway
          image: delta:cpu
          imagePullPolicy: IfNotPresent
          command: ["delta", "serve", "--no-worker"]
          envFrom:
            - configMapRef: {name: delta-config}
            - configMapRef: {name: delta-gateway-config}
            - secretRef: {name: delta-secrets}
          ports:
            - {name: http, containerPort: 8000}
          startupProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 2
            failureThreshold: 60
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          # uploads are checked and avatars exported on demand here: CPU, memory and /tmp
          resources:
            requests: {cpu: "1", memory: 2Gi, ephemeral-storage: 4Gi}
            limits: {memory: 4Gi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: uploads, mountPath: /data/uploads}
            - {name: tmp, mountPath: /tmp}
      volumes:
        - name: uploads
          persistentVolumeClaim: {claimName: delta-uploads}
        - name: tmp
          # an unpacked recording being checked, an export being made
          emptyDir: {sizeLimit: 20Gi}
---
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: delta-uploads
spec:
  # a ReadWriteMany class (NFS, CephFS, EFS, Filestore, ...) shared by the gateway replicas
  accessModes: [ReadWriteMany]
  resources:
    requests: {storage: 50Gi}
---
apiVersion: v1
kind: Service
metadata:
  name: delta-gateway
  labels: {app.kubernetes.io/name: delta-gateway}
spec:
  selector: {app.kubernetes.io/name: delta-gateway}
  ports:
    - {name: http, port: 80, targetPort: http}
---
apiVersion: networking.k8s.io/v1
kind: Ingress
metadata:
  name: delta-gateway
  annotations:
    # ingress-nginx: recordings up to DELTA_MAX_UPLOAD_MB (config.yaml), streamed, not buffered
    nginx.ingress.kubernetes.io/proxy-body-size: 2048m
    nginx.ingress.kubernetes.io/proxy-request-buffering: "off"
    nginx.ingress.kubernetes.io/proxy-read-timeout: "600"
    nginx.ingress.kubernetes.io/proxy-send-timeout: "600"
spec:
  ingressClassName: nginx
  tls:
    - hosts: [delta.example.org]
      secretName: delta-gateway-tls
  rules:
    - host: delta.example.org
      http:
        paths:
          - path: /
            pathType: Prefix
            backend:
              service:
                name: delta-gateway
                port: {name: http}
