# Three tsunami heights × two tide levels over the Yokosuka scenario at Δx = 2 m, the first 2 s of
# each (scenarios/BATCH_FORMAT.md). The bore's level is its crest above T.P.; the tide raises the still sea.
#   inundate batch scenarios/yokosuka/batch.yaml --jobs 2
# Outputs in out/batch/: a folder per case (with depth_max.tif and the other maps), batch_summary.csv, and
# ensemble/ (per-cell max and mean of the max depth, and the fraction of cases above 0.5 m and 2 m).
scenario: yokosuka.yaml
set:
  dx: 2.0
  duration: 2.0
  outputs.surface_meshes: false
sweep:
  mode: product
  parameters:
    scene.tsunami.level: [4.0, 6.0, 8.0]
    scene.bay.level: [0.0, 2.0]   # at Δx = 2 m a tide below +1 m would add no particle layer
