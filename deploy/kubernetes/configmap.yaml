# The server's configuration file (keys are the flag names without "--"; see
# deploy/zermelo-server.toml for every key). The Deployment mounts it at /etc/zermelo/ and adds,
# as flags (which override this file), what must agree with its resources: pool threads, cache
# bytes, queue size, and the health and metrics listeners.
apiVersion: v1
kind: ConfigMap
metadata:
  name: zermelo-server
  labels:
    app.kubernetes.io/name: zermelo-server
data:
  zermelo-server.toml: |
    # TLS and bearer tokens on the main port (the Secrets zermelo-tls and zermelo-tokens).
    listen = "0.0.0.0:50051"
    tls-cert = "/etc/zermelo/tls/tls.crt"
    tls-key = "/etc/zermelo/tls/tls.key"
    token-file = "/etc/zermelo/tokens/tokens"

    # The read-only forecast volume; ids are the file names without ".nc".
    forecast-dir = "/data/forecasts"
    # Loaded before the pod reports SERVING (the startupProbe waits for it).
    # preload = ["wa_RTOFS_global"]

    max-grid-vertices = 4000000
    max-departure-samples = 2000
    max-goals = 100
    max-sample-points = 10000
    max-deadline = 600

    # Seconds running calls get after SIGTERM before they are cancelled; the Deployment's
    # terminationGracePeriodSeconds (90) covers the preStop pause (5) plus this plus the exit.
    grace-period = 60

    builtins = true
    log-level = "info"
    # One JSON object per line, for the cluster's log collector (deploy/README.md, "Logs").
    log-format = "json"
