# SLURM execution (snakemake-executor-plugin-slurm):
#   snakemake --profile workflow/profiles/slurm --default-resources slurm_account=<account>
# Every rule declares threads (-> cpus_per_task), mem_mb and runtime (minutes); the values
# below apply to rules that do not. Set the partition/account of your site here or on the
# command line.
executor: slurm
jobs: 100
latency-wait: 60
retries: 1
rerun-incomplete: true
keep-going: true
default-resources:
  mem_mb: 1000
  runtime: 10
  slurm_partition: ""
  slurm_account: ""
