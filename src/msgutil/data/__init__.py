"""From a raster file to the field: raster, field, scene (the synthetic default), water
(the NDWI mask), provenance (checksums of inputs) and quicklook (the field's picture)."""
