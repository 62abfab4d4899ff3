# The headless Service: DNS returns every ready pod's address, so a gRPC client with
# dns:///zermelo-headless.zermelo.svc:50051 and the round_robin policy (issue 13 item 5) opens a
# connection to each replica and spreads its calls over them. The metrics port is here for
# Prometheus' endpoint discovery.
apiVersion: v1
kind: Service
metadata:
  name: zermelo-headless
  labels:
    app.kubernetes.io/name: zermelo-server
spec:
  clusterIP: None
  publishNotReadyAddresses: false
  selector:
    app.kubernetes.io/name: zermelo-server
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
      appProtocol: grpc
    - name: metrics
      port: 9464
      targetPort: metrics
      protocol: TCP
      appProtocol: http
