# The server calls no Kubernetes API: no token in the pods.
apiVersion: v1
kind: ServiceAccount
metadata:
  name: zermelo
automountServiceAccountToken: false
