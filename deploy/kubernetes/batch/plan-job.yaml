# An Indexed Job: pod i of N (its JOB_COMPLETION_INDEX, 0 to N-1) plans shard i of the missions
# in missions.json (zermelo-plan splits the list by --shard-index and --shard-count) and writes
# one JSON result per mission to /results (README.md, "A fleet's missions in one batch"). A pod
# that fails is retried with the same index and --resume keeps the results it already wrote, so
# the Job completes when every shard has been planned. Exit code 2 (a bad missions file or
# mission flags) fails the Job at once: a retry cannot help. Change completions and
# --shard-count together.
apiVersion: batch/v1
kind: Job
metadata:
  name: zermelo-plan
  labels:
    app.kubernetes.io/name: zermelo-plan
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 4
  backoffLimit: 16
  podFailurePolicy:
    rules:
      - action: FailJob
        onExitCodes:
          containerName: zermelo-plan
          operator: In
          values: [2]
  activeDeadlineSeconds: 21600
  ttlSecondsAfterFinished: 86400
  template:
    metadata:
      labels:
        app.kubernetes.io/name: zermelo-plan
    spec:
      restartPolicy: Never
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: zermelo-plan
          image: zermelo
          imagePullPolicy: IfNotPresent
          command: ["zermelo-plan"]
          args:
            - --missions
            - /missions/missions.json
            - --shard-index
            - $(JOB_COMPLETION_INDEX)
            - --shard-count
            - "8"
            - --out-dir
            - /results
            - --resume
          env:
            # The Job controller sets this too; declaring it makes $(JOB_COMPLETION_INDEX) in
            # args expand on every Kubernetes version that has Indexed Jobs.
            - name: JOB_COMPLETION_INDEX
              valueFrom:
                fieldRef:
                  fieldPath: metadata.annotations['batch.kubernetes.io/job-completion-index']
          resources:
            # A departure sweep samples on every CPU the pod has.
            requests:
              cpu: "2"
              memory: 2Gi
            limits:
              cpu: "2"
              memory: 2Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            privileged: false
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: missions
              mountPath: /missions
              readOnly: true
            - name: forecasts
              mountPath: /data/forecasts
              readOnly: true
            - name: results
              mountPath: /results
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: missions
          configMap:
            name: zermelo-missions
        - name: forecasts
          persistentVolumeClaim:
            claimName: zermelo-forecasts
            readOnly: true
        - name: results
          persistentVolumeClaim:
            claimName: zermelo-results
        - name: tmp
          emptyDir:
            medium: Memory
            sizeLimit: 16Mi
