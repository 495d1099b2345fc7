# Local profile (this 2-core machine). Used by `make run` through --workflow-profile.
cores: 2
rerun-incomplete: true
keep-going: true
printshellcmds: false
show-failed-logs: true
latency-wait: 5
