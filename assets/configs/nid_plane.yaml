# NID and the plane term only (the edge term off): on the simulated default drive this meets the
# accuracy target where the default misses it, but a shorter drive and KITTI 0009 end further off
# (README, Measured accuracy). Use with `roadcalib calibrate --config` or `roadcalib experiment --config`.
costs: {use_edge: false}
