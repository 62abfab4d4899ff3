# The planning service on Kubernetes: `kubectl apply -k deploy/kubernetes` (kubectl's built-in
# kustomize). Before that: put the image where the cluster pulls from (images: below), fill the
# Secret templates (secrets.yaml) and copy the forecasts into the PVC (pvc.yaml). Batch planning
# is the separate kustomization in batch/. deploy/README.md says more.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: zermelo
labels:
  - pairs:
      app.kubernetes.io/part-of: zermelo
    includeSelectors: false
resources:
  - namespace.yaml
  - serviceaccount.yaml
  - configmap.yaml
  - secrets.yaml
  - pvc.yaml
  - deployment.yaml
  - service.yaml
  - service-headless.yaml
  - hpa.yaml
  - pdb.yaml
  - networkpolicy.yaml
images:
  - name: zermelo
    newName: registry.example.org/zermelo/zermelo
    newTag: "0.1.0"
