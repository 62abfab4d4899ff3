# Broken on purpose (validate.mjs must reject it): an autoscaling/v1 field in an autoscaling/v2 HPA
# expect: /spec/targetCPUUtilizationPercentage: unknown field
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
  targetCPUUtilizationPercentage: 70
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
