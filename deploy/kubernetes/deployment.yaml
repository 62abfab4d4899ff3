# zermelo-server: stateless replicas, each with its own forecast cache (deploy/README.md, "How it
# scales"). Sizing: the pool runs one plan per CPU (--pool-threads 2 = the CPU request and limit);
# memory = forecast cache (--cache-bytes 2G) + what running plans hold (graph, field copy over
# the mission area: up to a few hundred MB each at the --max-grid-vertices limit, two at once,
# the queue's waiting jobs hold only their requests) + gRPC and the process, about 200 MB:
# requests = limits = 3Gi, the Guaranteed QoS class (not evicted first, CPU not shared).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: zermelo-server
  labels:
    app.kubernetes.io/name: zermelo-server
    app.kubernetes.io/component: planner
spec:
  replicas: 2
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: zermelo-server
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: zermelo-server
        app.kubernetes.io/component: planner
      annotations:
        # For a Prometheus that discovers pods by annotation (a PodMonitor does the same).
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
        prometheus.io/path: /metrics
    spec:
      serviceAccountName: zermelo
      automountServiceAccountToken: false
      # Above preStop (5 s) + --grace-period (60 s, configmap.yaml) + the exit: SIGKILL never
      # comes to a server still finishing its calls.
      terminationGracePeriodSeconds: 90
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: zermelo-server
      containers:
        - name: zermelo-server
          image: zermelo
          imagePullPolicy: IfNotPresent
          # Flags override the config file: these are the settings tied to this pod's resources
          # and ports (the health-only and metrics listeners among them).
          args:
            - --config=/etc/zermelo/zermelo-server.toml
            - --pool-threads=2
            - --queue-size=8
            - --cache-bytes=2G
            - --health-listen=0.0.0.0:50052
            - --metrics-listen=0.0.0.0:9464
          env:
            - name: ZERMELO_HEALTHCHECK_ADDRESS
              value: 127.0.0.1:50052
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
            - name: health
              containerPort: 50052
              protocol: TCP
            - name: metrics
              containerPort: 9464
              protocol: TCP
          resources:
            requests:
              cpu: "2"
              memory: 3Gi
            limits:
              cpu: "2"
              memory: 3Gi
          # Native gRPC probes (grpc.health.v1) on the plaintext health-only port: the main port
          # wants TLS and a token, which kubelet's probe cannot send. NOT_SERVING until the
          # preload list is loaded, and again from SIGTERM on.
          startupProbe:
            grpc:
              port: 50052
            periodSeconds: 5
            timeoutSeconds: 3
            failureThreshold: 120  # preloading large forecasts: up to 10 minutes
          readinessProbe:
            grpc:
              port: 50052
            periodSeconds: 5
            timeoutSeconds: 3
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 50052
            periodSeconds: 20
            timeoutSeconds: 5
            failureThreshold: 3
          lifecycle:
            # Endpoints controllers and clients' DNS see the pod leave before it stops taking
            # calls: kubelet runs this before SIGTERM.
            preStop:
              exec:
                command: ["sleep", "5"]
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            privileged: false
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: forecasts
              mountPath: /data/forecasts
              readOnly: true
            - name: config
              mountPath: /etc/zermelo/zermelo-server.toml
              subPath: zermelo-server.toml
              readOnly: true
            - name: tls
              mountPath: /etc/zermelo/tls
              readOnly: true
            - name: tokens
              mountPath: /etc/zermelo/tokens
              readOnly: true
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: forecasts
          persistentVolumeClaim:
            claimName: zermelo-forecasts
            readOnly: true
        - name: config
          configMap:
            name: zermelo-server
        - name: tls
          secret:
            secretName: zermelo-tls
            defaultMode: 288  # 0440: owner and the fsGroup read
        - name: tokens
          secret:
            secretName: zermelo-tokens
            defaultMode: 288  # 0440: owner and the fsGroup read
        # The server writes nothing; a small tmpfs for libraries that might want a /tmp.
        - name: tmp
          emptyDir:
            medium: Memory
            sizeLimit: 16Mi
