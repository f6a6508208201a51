# Delta on Kubernetes: `kubectl apply -k deploy/k8s` (after writing secrets.env, see the README).
# PostgreSQL, Redis and S3 are external services, named in config.yaml and secrets.env.
# KEDA (keda.sh/v1alpha1) must be installed in the cluster; the GPU workers need the NVIDIA
# device plugin (GPU operator). Schema-checked by tests/deploy; never applied to a cluster here.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: delta
labels:
  - pairs: {app.kubernetes.io/part-of: delta}
resources:
  - namespace.yaml
  - config.yaml
  - gateway.yaml
  - workers.yaml
  - autoscaling.yaml
  - disruption-budgets.yaml
# Credentials and URLs with passwords: copy secrets.env.example to secrets.env and fill it in.
# No name hash: KEDA's TriggerAuthentication names the Secret, which kustomize does not rewrite.
secretGenerator:
  - name: delta-secrets
    envs: [secrets.env]
    options: {disableNameSuffixHash: true}
# Where the images built from deploy/Dockerfile live (docker-compose.yml builds delta:cpu and
# delta:gpu): point these at your registry.
images:
  - {name: delta, newName: delta}
