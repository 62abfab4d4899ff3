# Zermelo's container image: zermelo-server (the planning service), zermelo (its CLI) and
# zermelo-plan (offline and batch planning), with zermelo-netcdf-probe beside them (the two that
# load netCDF-4 files run it to bound HDF5 on a damaged file, and look for it in their folder). Build from the repository root:
#   docker build -f deploy/Dockerfile -t zermelo .
#   podman build -f deploy/Dockerfile -t zermelo .           (or buildah bud --format docker ...)
# Use the docker image format with podman/buildah: the OCI format has no HEALTHCHECK.
# deploy/README.md says how to run it; deploy/test-container.sh builds and tests it.

# ---- builder: Debian's toolchain and -dev packages (scripts/setup.sh), the release build ----
FROM debian:bookworm-slim AS builder
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
# setup.sh alone first, so that a change to the sources does not reinstall the packages.
COPY scripts/setup.sh scripts/setup.sh
RUN bash scripts/setup.sh --build-only && rm -rf /var/lib/apt/lists/*
COPY . .
# The programs only (no tests: ZERMELO_BUILD_TESTS=OFF), compiled through ccache whose
# cache is a build cache mount: a rebuild after a small change compiles only what changed. The
# binaries are stripped: the runtime image carries no debug information.
RUN --mount=type=cache,target=/var/cache/zermelo-ccache,id=zermelo-ccache \
    export CCACHE_DIR=/var/cache/zermelo-ccache CCACHE_BASEDIR=/src CCACHE_NOHASHDIR=1 \
           CCACHE_MAXSIZE=2G \
 && cmake --preset release -DZERMELO_BUILD_TESTS=OFF \
 && cmake --build --preset release --target zermelo-server zermelo zermelo-plan zermelo-netcdf-probe \
 && { ccache --show-stats | grep -iE 'hits|misses' || true; }
RUN mkdir /out \
 && cp build/release/server/zermelo-server build/release/client/zermelo \
       build/release/plan/zermelo-plan build/release/server/zermelo-netcdf-probe /out/ \
 && strip --strip-unneeded /out/*

# ---- runtime: the shared libraries the programs link, and nothing to build with ----
FROM debian:bookworm-slim
# The Debian packages of every library the programs link directly (readelf -d NEEDED, then
# dpkg -S; deploy/test-container.sh checks this list against the built binaries). apt adds
# what those libraries need in turn; libc6, libstdc++6 and libgcc-s1 are in the base already.
# Nothing of apt's is kept: its package lists and caches (80 MB) would be a third of the image.
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libgrpc++1.51 libgrpc29 libprotobuf32 libabsl20220623 \
      libnetcdf19 libhdf5-103-1 libssl3 libproj25 libgeographiclib23 libspdlog1.10 libfmt9 \
      libprometheus-cpp-core1.0 libprometheus-cpp-pull1.0 libcivetweb1 \
      libstdc++6 libgcc-s1 libc6 \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/* /var/log/apt /var/log/dpkg.log
# A system user with a fixed numeric id (Kubernetes' runAsNonRoot checks the number) and no
# home: nothing is written outside the volumes, so the root filesystem may be read-only.
RUN groupadd --system --gid 10001 zermelo \
 && useradd --system --uid 10001 --gid 10001 --home-dir /nonexistent --no-create-home \
      --shell /usr/sbin/nologin zermelo \
 && mkdir -p /data/forecasts /etc/zermelo /results
COPY --from=builder /out/zermelo-server /out/zermelo /out/zermelo-plan /out/zermelo-netcdf-probe \
     /usr/local/bin/
COPY deploy/zermelo-server.toml /usr/share/zermelo/zermelo-server.example.toml

# Settings as ZERMELO_* variables (the flags' names), lowest precedence: a config file (given
# with --config or ZERMELO_CONFIG, e.g. mounted at /etc/zermelo/zermelo-server.toml) overrides
# them, and flags override both. Listening beyond loopback in plaintext needs
# ZERMELO_INSECURE=true (a trusted network) or TLS (ZERMELO_TLS_CERT, ZERMELO_TLS_KEY): the
# server refuses to start otherwise and says so.
ENV ZERMELO_LISTEN=0.0.0.0:50051 \
    ZERMELO_FORECAST_DIR=/data/forecasts \
    ZERMELO_HEALTHCHECK_ADDRESS=127.0.0.1:50051 \
    HDF5_USE_FILE_LOCKING=FALSE
# HDF5_USE_FILE_LOCKING: netCDF-4 files are HDF5, whose library locks files it opens; a
# read-only or network volume (NFS, a PVC) can refuse the lock, and nothing here writes them.

USER 10001:10001
WORKDIR /data
# gRPC (zermelo.v1.Planner, health, reflection); the plaintext health-only listener
# (--health-listen) and Prometheus metrics (--metrics-listen, /metrics) of deploy/README.md.
EXPOSE 50051 50052 9464
# Through the CLI's health call: SERVING exits 0, anything else fails the check. With TLS on the
# main port, point ZERMELO_HEALTHCHECK_ADDRESS at the plaintext health listener.
HEALTHCHECK --interval=30s --timeout=10s --start-period=120s --retries=3 \
  CMD ["sh", "-c", "exec zermelo health --quiet --timeout 5 --server \"$ZERMELO_HEALTHCHECK_ADDRESS\""]
# Logs go to stderr (one line per call); the one line on stdout gives the bound address.
# SIGTERM stops it gracefully (--grace-period) with exit 0.
STOPSIGNAL SIGTERM
ENTRYPOINT ["zermelo-server"]
