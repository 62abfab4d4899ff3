# One zermelo-server on one host: `docker compose -f deploy/compose.yaml up -d` (or
# podman-compose) from the repository root. The forecasts come from deploy/forecasts (paths here
# are relative to this file) or from $ZERMELO_FORECASTS. The gRPC port is published on the host's
# loopback only, where plaintext is fine (inside the container the server listens on 0.0.0.0,
# hence ZERMELO_INSECURE); to serve other machines, give it TLS (ZERMELO_TLS_CERT and
# ZERMELO_TLS_KEY naming files in a mounted /etc/zermelo/tls) and drop ZERMELO_INSECURE.
services:
  zermelo-server:
    image: zermelo:latest
    build:
      context: ..
      dockerfile: deploy/Dockerfile
    read_only: true
    tmpfs:
      - /tmp:size=16m
    user: "10001:10001"
    cap_drop: [ALL]
    security_opt:
      - no-new-privileges:true
    environment:
      ZERMELO_INSECURE: "true"
      ZERMELO_CACHE_BYTES: 2G
      ZERMELO_GRACE_PERIOD: "30"
      # ZERMELO_PRELOAD: wa_RTOFS_global
    volumes:
      - ${ZERMELO_FORECASTS:-./forecasts}:/data/forecasts:ro
    ports:
      - "127.0.0.1:50051:50051"
    # Above the grace period: running plans finish before the container is killed.
    stop_grace_period: 45s
    restart: unless-stopped
