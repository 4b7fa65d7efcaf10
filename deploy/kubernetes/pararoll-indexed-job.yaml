# Kubernetes Indexed Job: completions = number of shards; each pod runs shard
# $JOB_COMPLETION_INDEX of the ensemble and writes its partial result to a shared volume.
# A second Job runs the merge after this one completes (kubectl wait --for=condition=complete).
#
#   kubectl create configmap pararoll-config --from-file=ensemble.toml
#   kubectl apply -f deploy/kubernetes/pararoll-indexed-job.yaml
#   kubectl wait --for=condition=complete job/pararoll-shards --timeout=24h
#   kubectl apply -f deploy/kubernetes/pararoll-indexed-job.yaml -l stage=merge   # or the merge Job below
apiVersion: batch/v1
kind: Job
metadata:
  name: pararoll-shards
  labels: { app: pararoll, stage: shards }
spec:
  completionMode: Indexed
  completions: 16
  parallelism: 16
  backoffLimitPerIndex: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: pararoll:latest   # an image with the `pararoll` binary (cargo install --path crates/cli)
          command: ["/bin/sh", "-c"]
          args:
            - >-
              pararoll simulate --config /config/ensemble.toml
              --shard "${JOB_COMPLETION_INDEX}/16" > /results/part-${JOB_COMPLETION_INDEX}.json.tmp &&
              mv /results/part-${JOB_COMPLETION_INDEX}.json.tmp /results/part-${JOB_COMPLETION_INDEX}.json
          env:
            - { name: RAYON_NUM_THREADS, value: "2" }
          resources:
            requests: { cpu: "2", memory: "256Mi" }
          volumeMounts:
            - { name: config, mountPath: /config }
            - { name: results, mountPath: /results }
      volumes:
        - name: config
          configMap: { name: pararoll-config }
        - name: results
          persistentVolumeClaim: { claimName: pararoll-results }
---
apiVersion: batch/v1
kind: Job
metadata:
  name: pararoll-merge
  labels: { app: pararoll, stage: merge }
spec:
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: pararoll:latest
          command: ["/bin/sh", "-c", "pararoll merge /results/part-*.json > /results/summary.json"]
          volumeMounts:
            - { name: results, mountPath: /results }
      volumes:
        - name: results
          persistentVolumeClaim: { claimName: pararoll-results }
