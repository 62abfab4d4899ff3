# Broken on purpose (validate.mjs must reject it): a resource that does not exist
# expect: resources: deploymnet.yaml does not exist
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - deploymnet.yaml
