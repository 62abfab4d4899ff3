# Broken on purpose (validate.mjs must reject it): a Service port as a string
# expect: port must be integer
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
      port: "50051"
      targetPort: grpc
      protocol: TCP
      appProtocol: grpc
    - name: metrics
      port: 9464
      targetPort: metrics
      protocol: TCP
      appProtocol: http
