# The forecast files. The server pods mount this claim read-only; whatever refreshes the
# forecasts (a CronJob that downloads the new run, or a sidecar) mounts it read-write, so the
# claim is ReadWriteMany (an NFS or CephFS class, say). Write each new run under a new file
# name (an id per run, e.g. wa_RTOFS_global_20241029.nc) by writing to a hidden temporary name
# and renaming it into place: the servers list new files at once and never read a half-written
# one. A file replaced under the same name keeps being served from a server's cache until it is
# evicted or reloaded (`zermelo load ID --reload` against each pod). See deploy/README.md.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: zermelo-forecasts
  labels:
    app.kubernetes.io/name: zermelo-server
spec:
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 20Gi
