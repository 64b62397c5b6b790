# SLURM execution (snakemake-executor-plugin-slurm), one SLURM job per rule job:
#   export SBATCH_ACCOUNT=<account> SBATCH_PARTITION=<partition>   # if your site needs them
#   snakemake --profile workflow/profiles/slurm [targets]
#
# The profile asks the cluster (`scontrol show config`, when Snakemake starts) how job states
# can be followed, and never leaves a run polling for ever:
# - with job accounting (AccountingStorageType other than accounting_storage/none) and a
#   working `sacct`: the plugin's sacct status queries;
# - without accounting (`sacct` then exits 1 on every query, which the plugin ignores and
#   keeps polling): `squeue`, which needs finished jobs to stay listed longer than the
#   plugin's longest status interval (180 s): MinJobAge >= 300 (the SLURM default);
# - otherwise it stops at once with the reason and the setting to change. Passing
#   --slurm-status-command sacct|squeue on the command line skips the detection.
# Account and partition: SLURM's own SBATCH_ACCOUNT / SBATCH_PARTITION are handed to the
# plugin (so it does not try to guess an account); with accounting and no SBATCH_ACCOUNT,
# your default account (sacctmgr) is used. Every rule declares threads (-> cpus_per_task),
# mem_mb and runtime (minutes); default-resources apply to rules that do not.
# The project folder (.venv, results, .snakemake) must be on a filesystem the compute nodes
# see at the same path: jobs run the submitting venv's python.
__use_yte__: true

__definitions__:
  - import os, re, subprocess, sys
  - |
    def _say(msg):
        print(f"workflow/profiles/slurm: {msg}", file=sys.stderr)

    def _stop(msg):
        _say(msg)
        raise SystemExit(1)

    def _run(*cmd):
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=20)
        except (OSError, subprocess.TimeoutExpired) as err:
            return None, str(err)
        if proc.returncode != 0:
            lines = (proc.stderr or proc.stdout or f"exit {proc.returncode}").strip()
            return None, lines.splitlines()[-1]
        return proc.stdout, ""

    def _seconds(value):
        m = re.match(r"\s*(\d+)\s*(\w*)", value or "")
        if not m:
            return None
        return int(m.group(1)) * (3600 if m.group(2).lower() in ("h", "hour", "hours") else 1)

    def _choose():
        """(status command, None when given on the command line; account or None)."""
        given = any(a.split("=", 1)[0] == "--slurm-status-command" for a in sys.argv)
        out, err = _run("scontrol", "show", "config")
        if out is None:
            if given:
                return None, None
            _stop(f"cannot read the SLURM configuration (scontrol show config: {err}); "
                  "this profile submits with sbatch and needs a reachable SLURM")
        conf = dict(line.split("=", 1) for line in out.splitlines() if " = " in line)
        conf = {k.strip(): v.strip() for k, v in conf.items()}
        storage = conf.get("AccountingStorageType", "")
        age = _seconds(conf.get("MinJobAge"))
        accounting = storage not in ("", "accounting_storage/none")
        account = os.environ.get("SBATCH_ACCOUNT") or None
        if accounting and not account:
            user = os.environ.get("USER") or os.environ.get("LOGNAME") or ""
            out, _ = _run("sacctmgr", "-n", "-P", "show", "user", user,
                          "format=DefaultAccount")
            account = ((out or "").strip().splitlines() or [None])[0] or None
        note = (f"account {account}" if account else "no account (sbatch's default; the "
                "plugin's warnings that it cannot guess one are harmless)")
        if given:
            return None, account
        if accounting and _run("sacct", "-X", "-n", "-o", "JobIDRaw", "-S", "now")[0] is not None:
            _say(f"status command sacct (accounting: {storage}); {note}")
            return "sacct", account
        why = (f"{storage} but sacct fails" if accounting
               else "no job accounting, AccountingStorageType=accounting_storage/none")
        if age is not None and age >= 300:
            _say(f"status command squeue ({why}; MinJobAge={age} s); {note}")
            return "squeue", account
        fix = ("check sacct (slurmdbd reachable?) or set MinJobAge=300 (or more) in "
               "slurm.conf" if accounting else "set MinJobAge=300 (or more) in slurm.conf")
        _stop(f"cannot follow job states on this cluster: {why}, and MinJobAge={age} s is "
              "below 300 s, so squeue would lose finished jobs between status checks (up "
              f"to 180 s apart) and the run would wait for ever. Ask your admins to {fix}, "
              "or override this check with --slurm-status-command squeue (finished jobs may "
              "then be missed)")

    STATUS, ACCOUNT = _choose()
    PARTITION = os.environ.get("SBATCH_PARTITION") or None

executor: slurm
jobs: 100
latency-wait: 60
retries: 1
rerun-incomplete: true
keep-going: true
# First status check 10 s after a submission (plugin default 40 s): most jobs here take
# seconds to a minute. The interval grows by 10 s per check without news, up to 180 s.
slurm-init-seconds-before-status-checks: 10
?if STATUS:
  slurm-status-command: ?STATUS
default-resources:
  mem_mb: 1000
  runtime: 10
  ?if ACCOUNT:
    slurm_account: ?ACCOUNT
  ?if PARTITION:
    slurm_partition: ?PARTITION
