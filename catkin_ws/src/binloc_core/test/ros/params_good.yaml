# A binloc parameter file (binloc_replay --params, the component's ~params) for the params_file
# rostest: at most 3 hypotheses in the filter (the default keeps 64).
filter:
  max_hypotheses: 3
controller:
  rotation_rate: 0.4
