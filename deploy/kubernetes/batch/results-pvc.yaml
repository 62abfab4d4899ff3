# Where the batch pods write their results (one JSON file per mission), shared by all of them.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: zermelo-results
  labels:
    app.kubernetes.io/name: zermelo-plan
spec:
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 5Gi
