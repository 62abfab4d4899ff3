# More replicas when planning load grows: a busy pod runs its 2 pool threads flat out, so CPU
# utilisation (of the 2-CPU request) is the load signal. Scale down slowly: a removed pod loses
# its forecast cache and cancels what runs past its grace period.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: zermelo-server
  labels:
    app.kubernetes.io/name: zermelo-server
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: zermelo-server
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleUp:
      stabilizationWindowSeconds: 60
      policies:
        - type: Pods
          value: 2
          periodSeconds: 60
    scaleDown:
      stabilizationWindowSeconds: 600
      policies:
        - type: Pods
          value: 1
          periodSeconds: 300
