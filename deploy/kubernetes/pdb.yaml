# Voluntary disruptions (node drains, cluster upgrades) take one replica at a time.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: zermelo-server
  labels:
    app.kubernetes.io/name: zermelo-server
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: zermelo-server
