apiVersion: v1
kind: Namespace
metadata:
  name: zermelo
  labels:
    # The pods run as non-root, read-only, with no capabilities: the "restricted" profile.
    pod-security.kubernetes.io/enforce: restricted
