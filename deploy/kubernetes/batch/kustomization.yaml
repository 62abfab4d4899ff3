# Batch planning: a fleet's missions (or a long departure sweep) split over the pods of an
# Indexed Job, each planning its shard with zermelo-plan and writing one JSON result per mission
# to the results volume. Separate from the service (../) so that applying the service never
# starts a batch run:
#   kubectl -n zermelo create configmap zermelo-missions --from-file=missions.json
#   kubectl apply -k deploy/kubernetes/batch
# It reads the service's forecast claim (../pvc.yaml).
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: zermelo
labels:
  - pairs:
      app.kubernetes.io/part-of: zermelo
    includeSelectors: false
resources:
  - results-pvc.yaml
  - plan-job.yaml
images:
  - name: zermelo
    newName: registry.example.org/zermelo/zermelo
    newTag: "0.1.0"
