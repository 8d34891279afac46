# Real-data configuration: the reservoir of the Jasper Ridge AVIRIS scene alone.
# Use on top of the defaults, e.g.
#   snakemake --cores 2 --configfile config/config.yaml config/jasper_reservoir.yaml
#
# The scene and its caveats are those of config/jasper_ridge.yaml (data/README.md).
# Here the NDWI water mask makes soil, road and vegetation invalid, and the window frames
# the reservoir:
#   - NDWI = (G - NIR) / (G + NIR) from band 17 (557.07 nm) and band 50 (855.87 nm). On the
#     whole scene it is bimodal: land (soil, vegetation) -0.8 to -0.05, the road up to -0.03,
#     open water 0.45 to 0.9, and about 230 mixed shoreline pixels in between. The threshold
#     0.2 lies mid-way between the road's highest value and the water mode, and keeps mostly
#     land shoreline pixels out (0, the default, gives 3382 water pixels; 0.2 gives 3300).
#   - window [row_off, col_off, height, width] = [0, 2, 100, 61]: the bounding box of the
#     water (NDWI > 0.2, one connected region touching the top and bottom rows) on the whole
#     scene. [0, 26, 100, 20] is the largest rectangle of water only, usable without the mask.
#   - extent_m [48.8, 80.0]: 0.8 m per pixel on both axes (square pixels; the x scale of
#     config/jasper_ridge.yaml). An ASSUMPTION, as there: the scene is not georeferenced.
#   - a cell is valid only if its whole 5 x 5 footprint is water: 299 of the 625 cells.

field:
  raster: data/jasper_ridge/jasperRidge2_R198.img   # relative to the repo root
  window: [0, 2, 100, 61]
  extent_m: [48.8, 80.0]
  water_mask:
    enabled: true
    threshold: 0.2

# The free pilot fit's length scale ends on the lower bound of its search (0.5 m, less
# than one 0.8 m pixel): the pilot survey resolves no spatial correlation on the
# reservoir, and a fit on a bound is an error (gp.fixed). The length scale is held at
# that bound, the value earlier versions used without saying so; the signal variance
# and mean are the free fit's.
gp:
  fixed: {length_scale_m: 0.5}

output:
  dir: results/jasper_reservoir
