# Delta's image: the gateway and the CPU workers run from it (docker-compose.yml).
# Multi-stage: the build stage makes the virtual environment and the body-model files, the
# runtime stage copies them and runs as a non-root user. Nothing is downloaded at start.
FROM python:3.11.11-slim-bookworm AS build
RUN apt-get update && apt-get install -y --no-install-recommends libusb-1.0-0 libgl1 libgomp1 \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /app
COPY requirements.lock pyproject.toml README.md ./
RUN python -m venv /venv && /venv/bin/pip install --no-cache-dir uv==0.13.14 \
    && /venv/bin/uv pip sync --python /venv/bin/python requirements.lock
COPY delta_core delta_core
COPY services services
COPY clients clients
RUN /venv/bin/uv pip install --python /venv/bin/python --no-deps . ./clients/python
ENV DELTA_DATA_DIR=/data
RUN /venv/bin/delta setup

FROM python:3.11.11-slim-bookworm
RUN apt-get update && apt-get install -y --no-install-recommends libusb-1.0-0 libgl1 libgomp1 \
    && rm -rf /var/lib/apt/lists/* && useradd --create-home --uid 10001 delta
COPY --from=build /venv /venv
COPY --from=build --chown=delta /data /data
ENV PATH=/venv/bin:$PATH DELTA_DATA_DIR=/data DELTA_HOST=0.0.0.0
USER delta
EXPOSE 8000
CMD ["delta", "serve", "--no-worker"]
