# hadolint settings for deploy/Dockerfile (tests/deploy/test_dockerfile.py): every finding fails.
failure-threshold: info
ignored:
  # Debian removes superseded package versions from its mirrors at each point release, so
  # pinned apt versions break rebuilds; the pinned base image tag fixes the Debian release.
  - DL3008
