# Only the service's ports reach the pods: gRPC from anywhere the cluster routes (the main port
# has TLS and tokens; narrow `from` to your clients' namespaces if you can), health from the
# nodes (kubelet's probes; most network plugins let the node through anyway) and metrics from
# the monitoring namespace. The server opens no connection itself: no egress.
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: zermelo-server
  labels:
    app.kubernetes.io/name: zermelo-server
spec:
  podSelector:
    matchLabels:
      app.kubernetes.io/name: zermelo-server
  policyTypes: ["Ingress", "Egress"]
  ingress:
    - ports:
        - port: 50051
          protocol: TCP
    - from:
        - namespaceSelector:
            matchLabels:
              kubernetes.io/metadata.name: monitoring
      ports:
        - port: 9464
          protocol: TCP
    - from:
        - ipBlock:
            cidr: 10.0.0.0/8  # REPLACE with your nodes' CIDR (kubelet's probe source)
      ports:
        - port: 50052
          protocol: TCP
  egress: []
