# The bake cache the replicas and sweep tasks share (lucent --bake-redis lucent-redis:6379): a
# Redis without persistence, evicting the least recently used entries past its memory bound.
# lucent treats it as best effort: if it is gone, renders bake.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: lucent-redis
  labels: {app: lucent-redis}
spec:
  replicas: 1
  selector:
    matchLabels: {app: lucent-redis}
  template:
    metadata:
      labels: {app: lucent-redis}
    spec:
      containers:
        - name: redis
          image: redis:7
          args: ["--save", "", "--appendonly", "no", "--maxmemory", "2gb", "--maxmemory-policy", "allkeys-lru"]
          ports:
            - {name: redis, containerPort: 6379}
          resources:
            requests: {cpu: 250m, memory: 2Gi}
            limits: {memory: 3Gi}
---
apiVersion: v1
kind: Service
metadata:
  name: lucent-redis
spec:
  selector: {app: lucent-redis}
  ports:
    - {name: redis, port: 6379, targetPort: redis}
