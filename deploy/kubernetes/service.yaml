# The plain Service: one virtual IP, kube-proxy balances per connection. gRPC keeps one HTTP/2
# connection per channel, so a client sticks to one pod for the channel's life; clients that
# spread calls use the headless Service (service-headless.yaml) and round_robin.
apiVersion: v1
kind: Service
metadata:
  name: zermelo
  labels:
    app.kubernetes.io/name: zermelo-server
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: zermelo-server
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
      appProtocol: grpc
