# One host: gateway, CPU worker, Redis broker, SeaweedFS object storage (S3 API).
# Configuration from .env (see .env.example); set DELTA_SECRET_KEY and the S3 keys there.
# Not exercised by the test suite (no Docker engine on the CI machines); the deployment work
# (PostgreSQL, GPU workers, Kubernetes) is issue 12.
x-delta: &delta
  build: {context: ., dockerfile: deploy/Dockerfile}
  env_file: [.env]
  environment:
    DELTA_ENV: production
    DELTA_BROKER_URL: redis://redis:6379/0
    DELTA_STORAGE_URL: s3://delta
    DELTA_S3_ENDPOINT_URL: http://seaweedfs:8333
    DELTA_DATABASE_URL: sqlite:////state/delta.sqlite
  volumes: [state:/state]
  depends_on:
    redis: {condition: service_healthy}
    seaweedfs: {condition: service_started}

services:
  gateway:
    <<: *delta
    command: ["delta", "serve", "--no-worker"]
    ports: ["8000:8000"]
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/healthz')"]
      interval: 10s
      retries: 5
  worker:
    <<: *delta
    command: ["delta", "worker"]
  redis:
    image: redis:7.4-alpine
    volumes: [redis:/data]
    healthcheck: {test: ["CMD", "redis-cli", "ping"], interval: 5s, retries: 10}
  seaweedfs:
    image: chrislusf/seaweedfs:3.80
    command: ["server", "-s3", "-dir=/data"]
    volumes: [objects:/data]

volumes:
  state: {}
  redis: {}
  objects: {}
