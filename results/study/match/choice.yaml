candidates:
  water100_patch10m:
    always_successful_mean: 47.6
    distance: 2.67
    scene:
      patch_scales_m:
      - 10
      - 20
      - 30
      water_fraction: 1.0
  water100_patch20m:
    always_successful_mean: 45.266667
    distance: 0.336667
    scene:
      patch_scales_m:
      - 20
      - 40
      - 60
      water_fraction: 1.0
  water100_patch5m:
    always_successful_mean: 50.233333
    distance: 5.303333
    scene:
      patch_scales_m:
      - 5
      - 10
      - 15
      water_fraction: 1.0
  water40_patch10m:
    always_successful_mean: 55.066667
    distance: 10.136667
    scene:
      patch_scales_m:
      - 10
      - 20
      - 30
      water_fraction: 0.4
  water40_patch20m:
    always_successful_mean: 50.733333
    distance: 5.803333
    scene:
      patch_scales_m:
      - 20
      - 40
      - 60
      water_fraction: 0.4
  water40_patch5m:
    always_successful_mean: 62.8
    distance: 17.87
    scene:
      patch_scales_m:
      - 5
      - 10
      - 15
      water_fraction: 0.4
  water70_patch10m:
    always_successful_mean: 51.2
    distance: 6.27
    scene:
      patch_scales_m:
      - 10
      - 20
      - 30
      water_fraction: 0.7
  water70_patch20m:
    always_successful_mean: 46.966667
    distance: 2.036667
    scene:
      patch_scales_m:
      - 20
      - 40
      - 60
      water_fraction: 0.7
  water70_patch5m:
    always_successful_mean: 59.6
    distance: 14.67
    scene:
      patch_scales_m:
      - 5
      - 10
      - 15
      water_fraction: 0.7
chosen: water100_patch20m
scene:
  patch_scales_m:
  - 20
  - 40
  - 60
  water_fraction: 1.0
target_successful: 44.93
