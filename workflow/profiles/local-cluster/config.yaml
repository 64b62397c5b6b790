# A stand-in "cluster" on this machine, for testing the job-submission path without one:
# each job is submitted by submit.sh as a separate background process and polled by
# status.sh, exactly as the cluster-generic executor drives a real batch system.
#   snakemake --profile workflow/profiles/local-cluster
executor: cluster-generic
cluster-generic-submit-cmd: "workflow/profiles/local-cluster/submit.sh"
cluster-generic-status-cmd: "workflow/profiles/local-cluster/status.sh"
cluster-generic-cancel-cmd: "workflow/profiles/local-cluster/cancel.sh"
jobs: 2
latency-wait: 5
max-status-checks-per-second: 5
rerun-incomplete: true
default-resources:
  mem_mb: 1000
  runtime: 10
