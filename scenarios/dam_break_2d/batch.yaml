# A small sweep of the Martin & Moyce dam break (scenarios/BATCH_FORMAT.md): two column heights x two CFL
# numbers, the first 0.05 s of each (about a fifth of the full run).
#   inundate batch scenarios/dam_break_2d/batch.yaml --jobs 2
# Outputs in out/batch/: a folder per case and batch_summary.csv.
scenario: dam_break_2d.yaml
set:
  duration: 0.05
sweep:
  mode: product
  parameters:
    scene.column.max.1: [0.15, 0.2]
    solver.cfl: [0.1, 0.2]
