# TEMPLATES: replace the placeholders before applying (or create the Secrets yourself and drop
# this file from kustomization.yaml):
#   kubectl -n zermelo create secret tls zermelo-tls --cert=server.crt --key=server.key
#   kubectl -n zermelo create secret generic zermelo-tokens --from-file=tokens=./tokens
# Left as they are, the placeholders stop the server at start (a token file that holds no token
# is an error), rather than serving with a made-up secret.
apiVersion: v1
kind: Secret
metadata:
  name: zermelo-tls
  labels:
    app.kubernetes.io/name: zermelo-server
type: kubernetes.io/tls
stringData:
  tls.crt: |
    -----BEGIN CERTIFICATE-----
    REPLACE with the server's certificate chain (PEM), names: zermelo.zermelo.svc,
    zermelo-headless.zermelo.svc and *.zermelo-headless.zermelo.svc
    -----END CERTIFICATE-----
  tls.key: |
    -----BEGIN PRIVATE KEY-----
    REPLACE with the server's private key (PEM)
    -----END PRIVATE KEY-----
---
apiVersion: v1
kind: Secret
metadata:
  name: zermelo-tokens
  labels:
    app.kubernetes.io/name: zermelo-server
type: Opaque
stringData:
  # One bearer token per line, '#' comments; clients send "authorization: Bearer <token>".
  tokens: |
    # REPLACE: e.g. the output of `openssl rand -hex 32`, one line per client
