# Local execution profile (scripts/reproduce.sh passes it as --workflow-profile).
cores: all
rerun-incomplete: true
keep-going: true
show-failed-logs: true
default-resources:
  mem_mb: 1000
  runtime: 10
