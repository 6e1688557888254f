# A look-dev sweep as an indexed Job: completion index I of N renders the manifest's lines
# whose index is I modulo N (lucent render --shard I/N), writing its images and its report
# (lucent-report-I-of-N.jsonl) to a shared volume. The manifest comes from a ConfigMap; the
# models it names must be on the shared volume too. Bakes are shared through Redis.
apiVersion: batch/v1
kind: Job
metadata:
  name: lucent-sweep
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimit: 8
  template:
    spec:
      restartPolicy: Never
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        fsGroup: 10001
      containers:
        - name: lucent
          image: lucent:latest
          args: ["render", "--manifest", "/sweep/sweep.jsonl", "--out-dir", "/output/images", "--shard", "$(JOB_COMPLETION_INDEX)/8",
                 "--cache-dir", "/cache", "--bake-redis", "lucent-redis:6379", "-q"]
          resources:
            requests: {cpu: "2", memory: 2Gi}
            limits: {cpu: "2", memory: 4Gi}
          volumeMounts:
            - {name: sweep, mountPath: /sweep, readOnly: true}
            - {name: output, mountPath: /output}
            - {name: cache, mountPath: /cache}
      volumes:
        - name: sweep
          configMap: {name: lucent-sweep}
        - name: output
          persistentVolumeClaim: {claimName: lucent-output}
        - name: cache
          emptyDir: {}
