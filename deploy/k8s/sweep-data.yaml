# What a sweep reads and writes (sweep-job.yaml): one shared volume at /data holding the models
# (a manifest line's relative model path is read from /data, the manifest's folder) and the
# images and reports (/data/images); and the manifest itself, a ConfigMap mounted there as
# /data/sweep.jsonl. This ConfigMap is an example of two lines; replace it with your sweep's:
#   kubectl create configmap lucent-sweep --from-file=sweep.jsonl=SWEEP.jsonl --dry-run=client -o yaml | kubectl apply -f -
# (a ConfigMap holds at most 1 MiB: a larger sweep goes on the volume, next to the models).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: lucent-sweep-data
spec:
  accessModes: [ReadWriteMany]  # every task of the sweep mounts it at once
  resources:
    requests: {storage: 50Gi}
---
apiVersion: v1
kind: ConfigMap
metadata:
  name: lucent-sweep
data:
  sweep.jsonl: |
    {"output": "bunny-skin.png", "scene": {"model": {"uri": "models/bunny.glb"}, "materials": [{"match": "*", "translucency": {"preset": "skin"}}]}}
    {"output": "bunny-marble.png", "scene": {"model": {"uri": "models/bunny.glb"}, "materials": [{"match": "*", "translucency": {"preset": "marble"}}]}}
