# The non-secret DELTA_ settings of the pods, one ConfigMap per settings class (documented in
# .env.example): delta-config for both services (services/settings.py), delta-gateway-config
# for the gateway (services/api/settings.py), delta-worker-config for the workers
# (services/worker/settings.py). Credentials and URLs with passwords are in the Secret
# delta-secrets (secrets.env). A change reaches running pods on
# `kubectl rollout restart deployment -n delta`.
apiVersion: v1
kind: ConfigMap
metadata:
  name: delta-config
data:
  DELTA_ENV: production
  # the image's data folder: body-model files baked in, JAX cache and upload spool mounted
  DELTA_DATA_DIR: /data
  # s3://bucket[/prefix]; the bucket must exist
  DELTA_STORAGE_URL: s3://delta
  # the endpoint of SeaweedFS, MinIO, ...; remove the line for AWS S3
  DELTA_S3_ENDPOINT_URL: https://s3.example.org
  DELTA_S3_REGION: us-east-1
  # server-side encryption of stored objects: none, AES256 (SSE-S3) or aws:kms
  DELTA_S3_SSE: none
  # longer than the longest stage (DELTA_STAGE_TIME_LIMIT_S)
  DELTA_VISIBILITY_TIMEOUT_S: "7200"
  # how often beat sends the retention task (retention periods are per tenant)
  DELTA_RETENTION_INTERVAL_S: "3600"
---
apiVersion: v1
kind: ConfigMap
metadata:
  name: delta-gateway-config
data:
  DELTA_HOST: 0.0.0.0
  DELTA_PORT: "8000"
  # workers run in their own Deployments
  DELTA_EMBEDDED_WORKER: "false"
  DELTA_UNTIL_STAGE: stage3
  # the Ingress's proxy-body-size (gateway.yaml) must allow this
  DELTA_MAX_UPLOAD_MB: "2048"
  DELTA_UPLOAD_EXPIRY_H: "72"
  DELTA_RATE_LIMIT_PER_S: "200"
  DELTA_RATE_LIMIT_BURST: "1000"
  DELTA_DOWNLOAD_TTL_S: "300"
  DELTA_CORS_ORIGINS: "[]"
---
apiVersion: v1
kind: ConfigMap
metadata:
  name: delta-worker-config
data:
  # a worker's queue is set per Deployment (DELTA_QUEUES in workers.yaml)
  DELTA_CONCURRENCY: "1"
  # the workers' termination grace period (workers.yaml) exceeds this
  DELTA_STAGE_TIME_LIMIT_S: "3600"
  # stage 2 runs in parts of this many frames, spread over the stage2 Deployment's pods
  DELTA_STAGE2_FRAMES_PER_PART: "8"
