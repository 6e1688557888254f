# lucent serve on Kubernetes: replicas of two workers each (a worker is a render at a time on
# lavapipe, which uses every core it is given: 2 workers, 2 CPUs), ready on /readyz, live on
# /healthz, drained on SIGTERM within the 30 s request deadline (the grace period is longer),
# scaled on CPU, at least one kept through a voluntary disruption. Replicas share their bakes
# through Redis (redis.yaml); each keeps its own disk cache on an emptyDir.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: lucent
  labels: {app: lucent}
spec:
  replicas: 2
  selector:
    matchLabels: {app: lucent}
  template:
    metadata:
      labels: {app: lucent}
    spec:
      terminationGracePeriodSeconds: 45
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        fsGroup: 10001
      containers:
        - name: lucent
          image: localhost:5000/lucent:latest
          # Any Host: the Service is reached inside the cluster, by its name, not by a developer's browser
          # (put the Ingress's host name here instead of "*" if one serves it to browsers).
          args: ["serve", "--bind", "0.0.0.0", "--port", "8080", "--allowed-host", "*", "--workers", "2", "--queue", "8",
                 "--deadline-ms", "30000", "--cache-dir", "/cache", "--bake-redis", "lucent-redis:6379"]
          ports:
            - {name: http, containerPort: 8080}
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 2
            failureThreshold: 2
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            initialDelaySeconds: 5
            periodSeconds: 10
            failureThreshold: 3
          resources:
            requests: {cpu: "2", memory: 2Gi}
            limits: {cpu: "2", memory: 4Gi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: cache, mountPath: /cache}
      volumes:
        - name: cache
          emptyDir: {sizeLimit: 4Gi}
---
apiVersion: v1
kind: Service
metadata:
  name: lucent
spec:
  selector: {app: lucent}
  ports:
    - {name: http, port: 80, targetPort: http}
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: lucent
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: lucent}
  minReplicas: 2
  maxReplicas: 16
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: lucent
spec:
  minAvailable: 1
  selector:
    matchLabels: {app: lucent}
