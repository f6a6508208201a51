# Delta on one host: gateway (API and dashboard), CPU worker, beat (periodic retention), Redis
# broker, SeaweedFS object storage (S3 API), PostgreSQL job database (its schema upgraded by
# the one-shot migrate first); a GPU worker with `--profile gpu`.
#
#   cp .env.example .env    # then set DELTA_SECRET_KEY, DELTA_S3_ACCESS_KEY,
#                           # DELTA_S3_SECRET_KEY and POSTGRES_PASSWORD there
#   docker compose up -d --build                          # http://localhost:8000
#   docker compose --profile gpu up -d --build            # also the GPU worker
#   docker compose up -d --scale worker=3                 # more CPU workers
#
# Every container setting is a documented DELTA_ setting (.env.example); the ones fixed here
# (addresses of the other services, paths inside the image) override .env. `docker compose
# config` checks this file in CI (tests/deploy); images were never built or run there.
name: delta

x-delta: &delta
  image: delta:cpu
  build: {context: ., dockerfile: deploy/Dockerfile}
  env_file: [{path: .env, required: false}]
  environment: &delta-env
    DELTA_ENV: production
    DELTA_DATA_DIR: /data
    DELTA_SECRET_KEY: ${DELTA_SECRET_KEY:?set DELTA_SECRET_KEY in .env}
    DELTA_DATABASE_URL: postgresql+psycopg://delta:${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD in .env}@postgres:5432/delta
    DELTA_BROKER_URL: redis://redis:6379/0
    DELTA_STORAGE_URL: s3://delta
    DELTA_S3_ENDPOINT_URL: http://seaweedfs:8333
    DELTA_S3_ACCESS_KEY: ${DELTA_S3_ACCESS_KEY:?set DELTA_S3_ACCESS_KEY in .env}
    DELTA_S3_SECRET_KEY: ${DELTA_S3_SECRET_KEY:?set DELTA_S3_SECRET_KEY in .env}
  restart: unless-stopped
  depends_on:
    redis: {condition: service_healthy}
    postgres: {condition: service_healthy}
    s3-bucket: {condition: service_completed_successfully}
    migrate: {condition: service_completed_successfully}

# A worker is live when its Celery node answers a ping through the broker.
x-worker-healthcheck: &worker-healthcheck
  test: ["CMD", "python", "-c", "import socket, sys; from services.queue import create_celery; sys.exit(not create_celery().control.ping(destination=['celery@' + socket.gethostname()], timeout=5))"]
  interval: 60s
  timeout: 30s
  start_period: 60s
  retries: 3

services:
  gateway:
    <<: *delta
    command: ["delta", "serve", "--no-worker"]
    environment:
      <<: *delta-env
      DELTA_HOST: 0.0.0.0
      DELTA_PORT: 8000
      DELTA_EMBEDDED_WORKER: "false"
    ports: ["${GATEWAY_PORT:-8000}:8000"]
    volumes: [uploads:/data/uploads]
    healthcheck:
      # live (/healthz) and ready (/readyz: database, broker and bucket reachable)
      test: ["CMD", "python", "-c", "import urllib.request as u; [u.urlopen('http://127.0.0.1:8000' + p, timeout=5) for p in ('/healthz', '/readyz')]"]
      interval: 10s
      timeout: 10s
      start_period: 30s
      retries: 5

  worker:
    <<: *delta
    command: ["delta", "worker"]
    # its queues: DELTA_QUEUES of .env (all by default; ["export"] leaves the fitting stages
    # to the GPU worker)
    volumes: [jax-cache-cpu:/data/jax-cache]
    # warm shutdown: the running stage may finish; one cut short is delivered again after
    # DELTA_VISIBILITY_TIMEOUT_S (late acknowledgement)
    stop_grace_period: 10m
    healthcheck: *worker-healthcheck

  worker-gpu:
    <<: *delta
    profiles: [gpu]
    image: delta:gpu
    build:
      context: .
      dockerfile: deploy/Dockerfile
      args: {LOCK: deploy/requirements-gpu.lock, JAX_PLATFORMS: cuda}
    command: ["delta", "worker"]
    environment:
      <<: *delta-env
      DELTA_QUEUES: '["stage1","stage2","stage3"]'
      DELTA_CONCURRENCY: 1
      XLA_PYTHON_CLIENT_PREALLOCATE: "false"
    runtime: nvidia
    deploy:
      resources:
        reservations:
          devices: [{driver: nvidia, count: 1, capabilities: [gpu]}]
    volumes: [jax-cache-gpu:/data/jax-cache]
    stop_grace_period: 10m
    healthcheck: *worker-healthcheck

  # exactly one: Celery beat sends the periodic retention task (DELTA_RETENTION_INTERVAL_S);
  # no health check: it has no endpoint, and a beat that dies ends its container
  beat:
    <<: *delta
    command: ["delta", "beat"]

  # one-shot: the job database's schema to the head revision (Alembic revisions, delta db
  # upgrade) before the services above start; the workers only check it
  migrate:
    <<: *delta
    command: ["delta", "db", "upgrade"]
    restart: "no"
    depends_on:
      postgres: {condition: service_healthy}

  redis:
    image: redis:7.4.2-alpine
    # only a broker: append-only file so that queued stages survive a restart
    command: ["redis-server", "--appendonly", "yes", "--save", ""]
    restart: unless-stopped
    volumes: [redis:/data]
    healthcheck: {test: ["CMD", "redis-cli", "ping"], interval: 5s, timeout: 3s, retries: 10}

  seaweedfs:
    image: chrislusf/seaweedfs:4.48
    command: ["server", "-dir=/data", "-ip=seaweedfs", "-ip.bind=0.0.0.0", "-s3",
              "-s3.config=/etc/seaweedfs/s3.json"]
    restart: unless-stopped
    configs: [{source: s3-identities, target: /etc/seaweedfs/s3.json}]
    volumes: [objects:/data]
    healthcheck:
      test: ["CMD", "wget", "-q", "-O", "/dev/null", "http://127.0.0.1:8333/healthz"]
      interval: 5s
      timeout: 3s
      start_period: 20s
      retries: 20

  # one-shot: the bucket DELTA_STORAGE_URL names (an existing bucket is left as it is)
  s3-bucket:
    image: chrislusf/seaweedfs:4.48
    entrypoint: ["sh", "-c", "echo 's3.bucket.create -name delta' | weed shell -master=seaweedfs:9333"]
    depends_on:
      seaweedfs: {condition: service_healthy}

  postgres:
    image: postgres:16.6-bookworm
    restart: unless-stopped
    environment:
      POSTGRES_USER: delta
      POSTGRES_DB: delta
      POSTGRES_PASSWORD: ${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD in .env}
    volumes: [pgdata:/var/lib/postgresql/data]
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "delta", "-d", "delta"]
      interval: 5s
      timeout: 3s
      retries: 20

configs:
  s3-identities:
    content: |
      {"identities": [{"name": "delta",
        "actions": ["Admin", "Read", "Write", "List", "Tagging"],
        "credentials": [{"accessKey": "${DELTA_S3_ACCESS_KEY}",
                         "secretKey": "${DELTA_S3_SECRET_KEY}"}]}]}

volumes:
  uploads: {}
  jax-cache-cpu: {}
  jax-cache-gpu: {}
  redis: {}
  objects: {}
  pgdata: {}
