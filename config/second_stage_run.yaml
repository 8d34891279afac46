# The second stage of seeds, written by `msgutil plan-seeds` from the first stage's CI widths
# under results/study (docs/interpretations.md, "Second stage of seeds" and "The plan on paired
# widths"); it runs where study.second_stage.plan names this file.
# Only at team_matched, gp_l40, reads_values_l40, per_teammate_u, own_run_calibration, radius_cells, gp_l20, gp_zero_mean, default, jasper_reservoir, per_set_thresholds, gp_l10, patch_5m, reads_values, patch_40m, lake_mask, patch_20m, matched, fixed_thresholds; every other point keeps study.seeds.
rule: 'fewest seeds at which the 95% CI would be narrower than its margin: a claim''s
  CI, an equal-load comparison''s paired CI of the mean difference over the common
  loads'
cap: 150
first_stage_seeds: 30
frontier_widths: paired
points:
  default: 87
  lake_mask: 140
  patch_5m: 119
  patch_20m: 144
  patch_40m: 139
  jasper_reservoir: 104
  per_set_thresholds: 111
  per_teammate_u: 34
  own_run_calibration: 34
  fixed_thresholds: 148
  radius_cells: 42
  gp_l10: 118
  gp_l20: 56
  gp_l40: 105
  gp_zero_mean: 80
  reads_values: 125
  reads_values_l40: 31
  matched: 144
  team_matched: 126
frontier:
  default: 87
  jasper_reservoir: 104
  team_matched: 126
  gp_l40: 105
kept:
  frontier:
    team_matched: 30
    gp_l40: 53
  points:
    gp_l40: 53
    team_matched: 57
estimands:
- point: default
  kind: claim
  estimand: action_load
  width: 3.75
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: action_successful
  width: 2.6342
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: action_rmse_mean
  width: 0.3918
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.0953
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: reward_tradeoff_load
  width: 6.25
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: default
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 0.0112
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 0.3692
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: ego_tradeoff_load
  width: 6.25
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: default
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 0.404
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.28869999999999996
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 0.0112
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 0.3692
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: never_rmse
  width: 6.2474
  margin: 1.84
  seeds: 346
  first_stage_verdict: direction holds
  within_cap: false
- point: default
  kind: claim
  estimand: never_rmse_mean
  width: 8.4191
  margin: 1.84
  seeds: 629
  first_stage_verdict: direction holds
  within_cap: false
- point: default
  kind: claim
  estimand: never_rmse_field
  width: 1.9434
  margin: 1.84
  seeds: 34
  first_stage_verdict: direction holds
  within_cap: true
- point: default
  kind: claim
  estimand: never_rmse_field_mean
  width: 1.7616
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: default
  kind: claim
  estimand: never_rmse_largest
  width: 6.2474
  margin: 1.84
  seeds: 346
  first_stage_verdict: direction holds
  within_cap: false
- point: default
  kind: claim
  estimand: never_rmse_largest_mean
  width: 8.4876
  margin: 1.84
  seeds: 639
  first_stage_verdict: direction holds
  within_cap: false
- point: default
  kind: claim
  estimand: never_rmse_largest_field
  width: 1.9434
  margin: 1.84
  seeds: 34
  first_stage_verdict: direction holds
  within_cap: true
- point: default
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 1.7146000000000001
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: default
  kind: claim
  estimand: handshake
  width: 1.71e-05
  margin: 0.0005
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: claim
  estimand: successful_trend
  width: 0.007157000000000004
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: default
  kind: claim
  estimand: attempted_trend
  width: 0.006011000000000001
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: action_load
  width: 2.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: action_successful
  width: 2.6471999999999998
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: action_rmse_mean
  width: 0.4531
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.3195
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: reward_tradeoff_load
  width: 7.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 0.9161999999999999
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 1.0226
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: ego_tradeoff_load
  width: 7.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 0.8974
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.7964
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 0.9161999999999999
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 1.0226
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: never_rmse
  width: 13.334100000000001
  margin: 1.84
  seeds: 1576
  first_stage_verdict: direction holds
  within_cap: false
- point: lake_mask
  kind: claim
  estimand: never_rmse_mean
  width: 17.905
  margin: 1.84
  seeds: 2841
  first_stage_verdict: direction holds
  within_cap: false
- point: lake_mask
  kind: claim
  estimand: never_rmse_field
  width: 3.9659
  margin: 1.84
  seeds: 140
  first_stage_verdict: direction holds
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: never_rmse_field_mean
  width: 5.185600000000001
  margin: 1.84
  seeds: 239
  first_stage_verdict: direction holds
  within_cap: false
- point: lake_mask
  kind: claim
  estimand: never_rmse_largest
  width: 13.334100000000001
  margin: 1.84
  seeds: 1576
  first_stage_verdict: direction holds
  within_cap: false
- point: lake_mask
  kind: claim
  estimand: never_rmse_largest_mean
  width: 17.3214
  margin: 1.84
  seeds: 2659
  first_stage_verdict: direction holds
  within_cap: false
- point: lake_mask
  kind: claim
  estimand: never_rmse_largest_field
  width: 3.9659
  margin: 1.84
  seeds: 140
  first_stage_verdict: direction holds
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 4.9681
  margin: 1.84
  seeds: 219
  first_stage_verdict: direction holds
  within_cap: false
- point: lake_mask
  kind: claim
  estimand: handshake
  width: 0.000143247
  margin: 0.0005
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: successful_trend
  width: 0.008636000000000001
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: lake_mask
  kind: claim
  estimand: attempted_trend
  width: 0.008026
  margin: 0.01
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: action_load
  width: 0.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: action_successful
  width: 0.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: action_rmse_mean
  width: 0.0001
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.0364
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: reward_tradeoff_load
  width: 5.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 0.0003
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 0.1166
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: ego_tradeoff_load
  width: 5.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 0.0029000000000000002
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.1769
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 0.003
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 0.1271
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: never_rmse
  width: 3.6609
  margin: 1.84
  seeds: 119
  first_stage_verdict: inconclusive
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: never_rmse_mean
  width: 6.877700000000001
  margin: 1.84
  seeds: 420
  first_stage_verdict: direction holds
  within_cap: false
- point: patch_5m
  kind: claim
  estimand: never_rmse_field
  width: 1.1329000000000002
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: never_rmse_field_mean
  width: 0.9994000000000001
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: never_rmse_largest
  width: 3.6609
  margin: 1.84
  seeds: 119
  first_stage_verdict: inconclusive
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: never_rmse_largest_mean
  width: 6.8774
  margin: 1.84
  seeds: 420
  first_stage_verdict: direction holds
  within_cap: false
- point: patch_5m
  kind: claim
  estimand: never_rmse_largest_field
  width: 1.1329000000000002
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 0.9622000000000002
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: handshake
  width: 1.21e-07
  margin: 0.0005
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: successful_trend
  width: 0.0076909999999999965
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_5m
  kind: claim
  estimand: attempted_trend
  width: 0.004410000000000001
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: action_load
  width: 7.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: action_successful
  width: 6.071400000000001
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: action_rmse_mean
  width: 0.43489999999999995
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.4846
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: reward_tradeoff_load
  width: 8.75
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 1.286
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 0.8027
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: ego_tradeoff_load
  width: 8.75
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 1.2042
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.8798
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 1.3707
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 0.8037
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: never_rmse
  width: 10.9923
  margin: 1.84
  seeds: 1071
  first_stage_verdict: direction holds
  within_cap: false
- point: patch_20m
  kind: claim
  estimand: never_rmse_mean
  width: 17.2453
  margin: 1.84
  seeds: 2636
  first_stage_verdict: direction holds
  within_cap: false
- point: patch_20m
  kind: claim
  estimand: never_rmse_field
  width: 3.8499000000000003
  margin: 1.84
  seeds: 132
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: never_rmse_field_mean
  width: 4.0213
  margin: 1.84
  seeds: 144
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: never_rmse_largest
  width: 10.9923
  margin: 1.84
  seeds: 1071
  first_stage_verdict: direction holds
  within_cap: false
- point: patch_20m
  kind: claim
  estimand: never_rmse_largest_mean
  width: 17.1676
  margin: 1.84
  seeds: 2612
  first_stage_verdict: direction holds
  within_cap: false
- point: patch_20m
  kind: claim
  estimand: never_rmse_largest_field
  width: 3.8499000000000003
  margin: 1.84
  seeds: 132
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 3.7964999999999995
  margin: 1.84
  seeds: 128
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: handshake
  width: 0.000490493
  margin: 0.0005
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: successful_trend
  width: 0.007997999999999998
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_20m
  kind: claim
  estimand: attempted_trend
  width: 0.006374
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: action_load
  width: 15.0
  margin: 10.0
  seeds: 68
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: action_successful
  width: 9.6289
  margin: 10.0
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: action_rmse_mean
  width: 6.192500000000001
  margin: 1.84
  seeds: 340
  first_stage_verdict: inconclusive
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: action_rmse_field_mean
  width: 3.325
  margin: 1.84
  seeds: 98
  first_stage_verdict: inconclusive
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: reward_tradeoff_load
  width: 10.0
  margin: 10.0
  seeds: 31
  first_stage_verdict: negligible
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.1733
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 12.002699999999999
  margin: 1.84
  seeds: 1277
  first_stage_verdict: inconclusive
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 1.343
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 3.9105
  margin: 1.84
  seeds: 136
  first_stage_verdict: inconclusive
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: ego_tradeoff_load
  width: 15.0
  margin: 10.0
  seeds: 68
  first_stage_verdict: contradicted
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.1732
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 11.9293
  margin: 1.84
  seeds: 1262
  first_stage_verdict: reproduced
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 1.343
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 3.5471
  margin: 1.84
  seeds: 112
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.1733
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 13.729099999999999
  margin: 1.84
  seeds: 1671
  first_stage_verdict: inconclusive
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 1.343
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 3.959
  margin: 1.84
  seeds: 139
  first_stage_verdict: inconclusive
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: never_rmse
  width: 14.4921
  margin: 1.84
  seeds: 1862
  first_stage_verdict: inconclusive
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: never_rmse_mean
  width: 25.2975
  margin: 1.84
  seeds: 5671
  first_stage_verdict: inconclusive
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: never_rmse_field
  width: 9.797500000000001
  margin: 1.84
  seeds: 851
  first_stage_verdict: direction holds
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: never_rmse_field_mean
  width: 8.4455
  margin: 1.84
  seeds: 633
  first_stage_verdict: direction holds
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: never_rmse_largest
  width: 14.4921
  margin: 1.84
  seeds: 1862
  first_stage_verdict: inconclusive
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: never_rmse_largest_mean
  width: 22.561600000000002
  margin: 1.84
  seeds: 4511
  first_stage_verdict: inconclusive
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: never_rmse_largest_field
  width: 9.7075
  margin: 1.84
  seeds: 836
  first_stage_verdict: direction holds
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 7.8919
  margin: 1.84
  seeds: 552
  first_stage_verdict: direction holds
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: handshake
  width: 0.0053762919999999995
  margin: 0.0005
  seeds: 3469
  first_stage_verdict: inconclusive
  within_cap: false
- point: patch_40m
  kind: claim
  estimand: successful_trend
  width: 0.008102999999999999
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: patch_40m
  kind: claim
  estimand: attempted_trend
  width: 0.011515000000000001
  margin: 0.01
  seeds: 40
  first_stage_verdict: direction holds
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: action_load
  width: 10.0
  margin: 10.0
  seeds: 31
  first_stage_verdict: inconclusive
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: action_successful
  width: 7.7166
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: action_rmse_mean
  width: 0.1673
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.0834
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: reward_tradeoff_load
  width: 10.0
  margin: 10.0
  seeds: 31
  first_stage_verdict: contradicted
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 2.5053
  margin: 1.84
  seeds: 56
  first_stage_verdict: contradicted
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 0.2014
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: ego_tradeoff_load
  width: 10.0
  margin: 10.0
  seeds: 31
  first_stage_verdict: contradicted
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 2.9726
  margin: 1.84
  seeds: 79
  first_stage_verdict: direction holds
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.31679999999999997
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 2.5053
  margin: 1.84
  seeds: 56
  first_stage_verdict: contradicted
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 0.2014
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: never_rmse
  width: 4.3046
  margin: 1.84
  seeds: 165
  first_stage_verdict: inconclusive
  within_cap: false
- point: jasper_reservoir
  kind: claim
  estimand: never_rmse_mean
  width: 6.6921
  margin: 1.84
  seeds: 397
  first_stage_verdict: direction holds
  within_cap: false
- point: jasper_reservoir
  kind: claim
  estimand: never_rmse_field
  width: 1.1815000000000002
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: never_rmse_field_mean
  width: 0.9826999999999999
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: never_rmse_largest
  width: 4.3046
  margin: 1.84
  seeds: 165
  first_stage_verdict: inconclusive
  within_cap: false
- point: jasper_reservoir
  kind: claim
  estimand: never_rmse_largest_mean
  width: 6.2221
  margin: 1.84
  seeds: 344
  first_stage_verdict: direction holds
  within_cap: false
- point: jasper_reservoir
  kind: claim
  estimand: never_rmse_largest_field
  width: 1.1815000000000002
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 0.8669
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: handshake
  width: 0.0
  margin: 0.0005
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: successful_trend
  width: 0.009166999999999995
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: jasper_reservoir
  kind: claim
  estimand: attempted_trend
  width: 0.009481
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: action_load
  width: 3.75
  margin: 10.0
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: action_successful
  width: 4.9395999999999995
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: action_rmse_mean
  width: 0.6064999999999999
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.1235
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: reward_tradeoff_load
  width: 7.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 3.5242000000000004
  margin: 1.84
  seeds: 111
  first_stage_verdict: inconclusive
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0261
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 0.4398
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: ego_tradeoff_load
  width: 5.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 3.1479
  margin: 1.84
  seeds: 88
  first_stage_verdict: direction holds
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.03
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.4765999999999999
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 3.5242000000000004
  margin: 1.84
  seeds: 111
  first_stage_verdict: inconclusive
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0261
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 0.4398
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: never_rmse
  width: 6.2474
  margin: 1.84
  seeds: 346
  first_stage_verdict: direction holds
  within_cap: false
- point: per_set_thresholds
  kind: claim
  estimand: never_rmse_mean
  width: 8.4191
  margin: 1.84
  seeds: 629
  first_stage_verdict: direction holds
  within_cap: false
- point: per_set_thresholds
  kind: claim
  estimand: never_rmse_field
  width: 1.9434
  margin: 1.84
  seeds: 34
  first_stage_verdict: direction holds
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: never_rmse_field_mean
  width: 1.7616
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: never_rmse_largest
  width: 6.2474
  margin: 1.84
  seeds: 346
  first_stage_verdict: direction holds
  within_cap: false
- point: per_set_thresholds
  kind: claim
  estimand: never_rmse_largest_mean
  width: 7.3308
  margin: 1.84
  seeds: 477
  first_stage_verdict: direction holds
  within_cap: false
- point: per_set_thresholds
  kind: claim
  estimand: never_rmse_largest_field
  width: 1.9434
  margin: 1.84
  seeds: 34
  first_stage_verdict: direction holds
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 1.5855000000000001
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: handshake
  width: 0.0009042900000000001
  margin: 0.0005
  seeds: 99
  first_stage_verdict: inconclusive
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: successful_trend
  width: 0.007946000000000002
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: per_set_thresholds
  kind: claim
  estimand: attempted_trend
  width: 0.011589
  margin: 0.01
  seeds: 41
  first_stage_verdict: direction holds
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: action_load
  width: 5.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: action_successful
  width: 5.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: action_rmse_mean
  width: 0.3918
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.10149999999999999
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: reward_tradeoff_load
  width: 6.25
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 0.0252
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 0.34149999999999997
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: ego_tradeoff_load
  width: 6.25
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 0.4088
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.5755
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 0.025599999999999998
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 0.3458
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: never_rmse
  width: 6.2474
  margin: 1.84
  seeds: 346
  first_stage_verdict: direction holds
  within_cap: false
- point: per_teammate_u
  kind: claim
  estimand: never_rmse_mean
  width: 8.4191
  margin: 1.84
  seeds: 629
  first_stage_verdict: direction holds
  within_cap: false
- point: per_teammate_u
  kind: claim
  estimand: never_rmse_field
  width: 1.9434
  margin: 1.84
  seeds: 34
  first_stage_verdict: direction holds
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: never_rmse_field_mean
  width: 1.7616
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: never_rmse_largest
  width: 6.2474
  margin: 1.84
  seeds: 346
  first_stage_verdict: direction holds
  within_cap: false
- point: per_teammate_u
  kind: claim
  estimand: never_rmse_largest_mean
  width: 8.492
  margin: 1.84
  seeds: 640
  first_stage_verdict: direction holds
  within_cap: false
- point: per_teammate_u
  kind: claim
  estimand: never_rmse_largest_field
  width: 1.9434
  margin: 1.84
  seeds: 34
  first_stage_verdict: direction holds
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 1.661
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: handshake
  width: 1.2266e-05
  margin: 0.0005
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: successful_trend
  width: 0.007238000000000001
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: per_teammate_u
  kind: claim
  estimand: attempted_trend
  width: 0.006814000000000001
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: action_load
  width: 5.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: action_successful
  width: 3.6388000000000003
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: action_rmse_mean
  width: 0.3918
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.1018
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: reward_tradeoff_load
  width: 7.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 0.0118
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 0.3712
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: ego_tradeoff_load
  width: 7.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 0.4036
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.2853
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 0.0118
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 0.3712
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: never_rmse
  width: 6.2474
  margin: 1.84
  seeds: 346
  first_stage_verdict: direction holds
  within_cap: false
- point: own_run_calibration
  kind: claim
  estimand: never_rmse_mean
  width: 8.4191
  margin: 1.84
  seeds: 629
  first_stage_verdict: direction holds
  within_cap: false
- point: own_run_calibration
  kind: claim
  estimand: never_rmse_field
  width: 1.9434
  margin: 1.84
  seeds: 34
  first_stage_verdict: direction holds
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: never_rmse_field_mean
  width: 1.7616
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: never_rmse_largest
  width: 6.2474
  margin: 1.84
  seeds: 346
  first_stage_verdict: direction holds
  within_cap: false
- point: own_run_calibration
  kind: claim
  estimand: never_rmse_largest_mean
  width: 8.4875
  margin: 1.84
  seeds: 639
  first_stage_verdict: direction holds
  within_cap: false
- point: own_run_calibration
  kind: claim
  estimand: never_rmse_largest_field
  width: 1.9434
  margin: 1.84
  seeds: 34
  first_stage_verdict: direction holds
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 1.7257
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: handshake
  width: 1.7101e-05
  margin: 0.0005
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: successful_trend
  width: 0.0071400000000000005
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: own_run_calibration
  kind: claim
  estimand: attempted_trend
  width: 0.006182999999999999
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: action_load
  width: 12.5
  margin: 10.0
  seeds: 47
  first_stage_verdict: direction holds
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: action_successful
  width: 8.333400000000001
  margin: 10.0
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: action_rmse_mean
  width: 1.8820000000000001
  margin: 1.84
  seeds: 32
  first_stage_verdict: negligible
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.1858
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: reward_tradeoff_load
  width: 16.25
  margin: 10.0
  seeds: 80
  first_stage_verdict: inconclusive
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.4218
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 8.0542
  margin: 1.84
  seeds: 575
  first_stage_verdict: inconclusive
  within_cap: false
- point: fixed_thresholds
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 1.2238
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 1.4958
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: ego_tradeoff_load
  width: 11.25
  margin: 10.0
  seeds: 38
  first_stage_verdict: contradicted
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.4225
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 4.7972
  margin: 1.84
  seeds: 204
  first_stage_verdict: direction holds
  within_cap: false
- point: fixed_thresholds
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 1.1031
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.8616999999999999
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.4218
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 8.0542
  margin: 1.84
  seeds: 575
  first_stage_verdict: inconclusive
  within_cap: false
- point: fixed_thresholds
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 1.2238
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 1.4958
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: never_rmse
  width: 6.2474
  margin: 1.84
  seeds: 346
  first_stage_verdict: direction holds
  within_cap: false
- point: fixed_thresholds
  kind: claim
  estimand: never_rmse_mean
  width: 8.4191
  margin: 1.84
  seeds: 629
  first_stage_verdict: direction holds
  within_cap: false
- point: fixed_thresholds
  kind: claim
  estimand: never_rmse_field
  width: 1.9434
  margin: 1.84
  seeds: 34
  first_stage_verdict: direction holds
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: never_rmse_field_mean
  width: 1.7616
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: never_rmse_largest
  width: 6.2734
  margin: 1.84
  seeds: 349
  first_stage_verdict: direction holds
  within_cap: false
- point: fixed_thresholds
  kind: claim
  estimand: never_rmse_largest_mean
  width: 8.5075
  margin: 1.84
  seeds: 642
  first_stage_verdict: direction holds
  within_cap: false
- point: fixed_thresholds
  kind: claim
  estimand: never_rmse_largest_field
  width: 1.7897
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 1.0997999999999999
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: handshake
  width: 0.001106935
  margin: 0.0005
  seeds: 148
  first_stage_verdict: inconclusive
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: successful_trend
  width: 0.006252000000000001
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: fixed_thresholds
  kind: claim
  estimand: attempted_trend
  width: 0.011273000000000002
  margin: 0.01
  seeds: 39
  first_stage_verdict: direction holds
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: action_load
  width: 5.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: action_successful
  width: 2.2457000000000003
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: action_rmse_mean
  width: 0.4135
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.0852
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: reward_tradeoff_load
  width: 3.75
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 0.049300000000000004
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 0.1224
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: ego_tradeoff_load
  width: 3.75
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 0.37170000000000003
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.2065
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 0.0665
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 0.1254
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: never_rmse
  width: 6.604
  margin: 1.84
  seeds: 387
  first_stage_verdict: direction holds
  within_cap: false
- point: radius_cells
  kind: claim
  estimand: never_rmse_mean
  width: 8.526
  margin: 1.84
  seeds: 645
  first_stage_verdict: direction holds
  within_cap: false
- point: radius_cells
  kind: claim
  estimand: never_rmse_field
  width: 2.0791
  margin: 1.84
  seeds: 39
  first_stage_verdict: direction holds
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: never_rmse_field_mean
  width: 1.8161999999999998
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: never_rmse_largest
  width: 6.604
  margin: 1.84
  seeds: 387
  first_stage_verdict: direction holds
  within_cap: false
- point: radius_cells
  kind: claim
  estimand: never_rmse_largest_mean
  width: 8.5348
  margin: 1.84
  seeds: 646
  first_stage_verdict: direction holds
  within_cap: false
- point: radius_cells
  kind: claim
  estimand: never_rmse_largest_field
  width: 2.0791
  margin: 1.84
  seeds: 39
  first_stage_verdict: direction holds
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 1.7763
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: handshake
  width: 1.519e-06
  margin: 0.0005
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: successful_trend
  width: 0.011705
  margin: 0.01
  seeds: 42
  first_stage_verdict: direction holds
  within_cap: true
- point: radius_cells
  kind: claim
  estimand: attempted_trend
  width: 0.004417999999999998
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: action_load
  width: 7.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: action_successful
  width: 6.25
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: action_rmse_mean
  width: 6.885000000000001
  margin: 1.84
  seeds: 421
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: action_rmse_field_mean
  width: 6.4857
  margin: 1.84
  seeds: 373
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: reward_tradeoff_load
  width: 10.0
  margin: 10.0
  seeds: 31
  first_stage_verdict: contradicted
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 5.456099999999999
  margin: 1.84
  seeds: 264
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 3.6437
  margin: 1.84
  seeds: 118
  first_stage_verdict: inconclusive
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: ego_tradeoff_load
  width: 10.0
  margin: 10.0
  seeds: 31
  first_stage_verdict: contradicted
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 8.9647
  margin: 1.84
  seeds: 713
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 9.0668
  margin: 1.84
  seeds: 729
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 7.0465
  margin: 1.84
  seeds: 440
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 4.6573
  margin: 1.84
  seeds: 193
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: never_rmse
  width: 40.056799999999996
  margin: 1.84
  seeds: 14218
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: never_rmse_mean
  width: 51.2176
  margin: 1.84
  seeds: 23245
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: never_rmse_field
  width: 13.4343
  margin: 1.84
  seeds: 1600
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: never_rmse_field_mean
  width: 13.7242
  margin: 1.84
  seeds: 1670
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: never_rmse_largest
  width: 40.056799999999996
  margin: 1.84
  seeds: 14218
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: never_rmse_largest_mean
  width: 50.264599999999994
  margin: 1.84
  seeds: 22388
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: never_rmse_largest_field
  width: 13.4343
  margin: 1.84
  seeds: 1600
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 13.000399999999999
  margin: 1.84
  seeds: 1498
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: handshake
  width: 0.001486639
  margin: 0.0005
  seeds: 266
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l10
  kind: claim
  estimand: successful_trend
  width: 0.008562999999999994
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_l10
  kind: claim
  estimand: attempted_trend
  width: 0.009062
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: action_load
  width: 5.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: action_successful
  width: 5.8903
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: action_rmse_mean
  width: 8.2591
  margin: 1.84
  seeds: 605
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: action_rmse_field_mean
  width: 6.6945
  margin: 1.84
  seeds: 398
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: reward_tradeoff_load
  width: 12.5
  margin: 10.0
  seeds: 47
  first_stage_verdict: contradicted
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 2.4931
  margin: 1.84
  seeds: 56
  first_stage_verdict: contradicted
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 24.852899999999998
  margin: 1.84
  seeds: 5474
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 9.6211
  margin: 1.84
  seeds: 821
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: ego_tradeoff_load
  width: 8.75
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 2.4931
  margin: 1.84
  seeds: 56
  first_stage_verdict: inconclusive
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 31.9283
  margin: 1.84
  seeds: 9034
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.2491
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 12.6462
  margin: 1.84
  seeds: 1418
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 2.4931
  margin: 1.84
  seeds: 56
  first_stage_verdict: contradicted
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 27.5142
  margin: 1.84
  seeds: 6709
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.2491
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 9.9985
  margin: 1.84
  seeds: 886
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: never_rmse
  width: 69.0581
  margin: 1.84
  seeds: 42259
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: never_rmse_mean
  width: 64.4293
  margin: 1.84
  seeds: 36784
  first_stage_verdict: direction holds
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: never_rmse_field
  width: 25.478099999999998
  margin: 1.84
  seeds: 5753
  first_stage_verdict: direction holds
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: never_rmse_field_mean
  width: 27.1102
  margin: 1.84
  seeds: 6513
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: never_rmse_largest
  width: 69.2889
  margin: 1.84
  seeds: 42542
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: never_rmse_largest_mean
  width: 58.97
  margin: 1.84
  seeds: 30814
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: never_rmse_largest_field
  width: 25.478099999999998
  margin: 1.84
  seeds: 5753
  first_stage_verdict: direction holds
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 23.576999999999998
  margin: 1.84
  seeds: 4926
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: handshake
  width: 0.016810217
  margin: 0.0005
  seeds: 33911
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l20
  kind: claim
  estimand: successful_trend
  width: 0.007979
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_l20
  kind: claim
  estimand: attempted_trend
  width: 0.008629999999999999
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: action_load
  width: 2.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: action_successful
  width: 5.5873
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: action_rmse_mean
  width: 5.4314
  margin: 1.84
  seeds: 262
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: action_rmse_field_mean
  width: 2.2839
  margin: 1.84
  seeds: 47
  first_stage_verdict: inconclusive
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: reward_tradeoff_load
  width: 12.5
  margin: 10.0
  seeds: 47
  first_stage_verdict: contradicted
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 55.6035
  margin: 1.84
  seeds: 27397
  first_stage_verdict: contradicted
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 20.281499999999998
  margin: 1.84
  seeds: 3645
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: ego_tradeoff_load
  width: 7.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 55.4371
  margin: 1.84
  seeds: 27233
  first_stage_verdict: reproduced
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 21.5657
  margin: 1.84
  seeds: 4122
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 56.0331
  margin: 1.84
  seeds: 27822
  first_stage_verdict: contradicted
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 22.0342
  margin: 1.84
  seeds: 4303
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: never_rmse
  width: 132.4577
  margin: 1.84
  seeds: 155468
  first_stage_verdict: reproduced
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: never_rmse_mean
  width: 140.4936
  margin: 1.84
  seeds: 174904
  first_stage_verdict: reproduced
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: never_rmse_field
  width: 97.7828
  margin: 1.84
  seeds: 84725
  first_stage_verdict: direction holds
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: never_rmse_field_mean
  width: 61.839499999999994
  margin: 1.84
  seeds: 33886
  first_stage_verdict: direction holds
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: never_rmse_largest
  width: 132.4577
  margin: 1.84
  seeds: 155468
  first_stage_verdict: reproduced
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: never_rmse_largest_mean
  width: 127.2858
  margin: 1.84
  seeds: 143564
  first_stage_verdict: reproduced
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: never_rmse_largest_field
  width: 97.7828
  margin: 1.84
  seeds: 84725
  first_stage_verdict: direction holds
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 61.37780000000001
  margin: 1.84
  seeds: 33382
  first_stage_verdict: direction holds
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: handshake
  width: 0.007643383
  margin: 0.0005
  seeds: 7011
  first_stage_verdict: inconclusive
  within_cap: false
- point: gp_l40
  kind: claim
  estimand: successful_trend
  width: 0.007210000000000001
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_l40
  kind: claim
  estimand: attempted_trend
  width: 0.005816
  margin: 0.01
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: action_load
  width: 0.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: action_successful
  width: 0.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: action_rmse_mean
  width: 0.14679999999999999
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.09029999999999999
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: reward_tradeoff_load
  width: 2.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 0.2607
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 0.3091
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: ego_tradeoff_load
  width: 2.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 0.25620000000000004
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.33799999999999997
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 0.2651
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 0.3091
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: never_rmse
  width: 6.2424
  margin: 1.84
  seeds: 346
  first_stage_verdict: direction holds
  within_cap: false
- point: gp_zero_mean
  kind: claim
  estimand: never_rmse_mean
  width: 6.677900000000001
  margin: 1.84
  seeds: 396
  first_stage_verdict: direction holds
  within_cap: false
- point: gp_zero_mean
  kind: claim
  estimand: never_rmse_field
  width: 2.9965
  margin: 1.84
  seeds: 80
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: never_rmse_field_mean
  width: 1.8348999999999998
  margin: 1.84
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: never_rmse_largest
  width: 6.2424
  margin: 1.84
  seeds: 346
  first_stage_verdict: direction holds
  within_cap: false
- point: gp_zero_mean
  kind: claim
  estimand: never_rmse_largest_mean
  width: 6.727799999999999
  margin: 1.84
  seeds: 402
  first_stage_verdict: direction holds
  within_cap: false
- point: gp_zero_mean
  kind: claim
  estimand: never_rmse_largest_field
  width: 2.9965
  margin: 1.84
  seeds: 80
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 1.9000000000000004
  margin: 1.84
  seeds: 32
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: handshake
  width: 0.000171239
  margin: 0.0005
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: successful_trend
  width: 0.0066860000000000044
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: gp_zero_mean
  kind: claim
  estimand: attempted_trend
  width: 0.005066000000000001
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: reads_values
  kind: claim
  estimand: action_load
  width: 0.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: action_successful
  width: 0.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: action_rmse_mean
  width: 1.9361
  margin: 1.84
  seeds: 34
  first_stage_verdict: inconclusive
  within_cap: true
- point: reads_values
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.5573
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: reward_tradeoff_load
  width: 2.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 0.785
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 0.5777
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: ego_tradeoff_load
  width: 2.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 3.7455000000000003
  margin: 1.84
  seeds: 125
  first_stage_verdict: inconclusive
  within_cap: true
- point: reads_values
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.8501
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 1.8121
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 0.5524
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: never_rmse
  width: 0.1358
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: never_rmse_mean
  width: 6.472099999999999
  margin: 1.84
  seeds: 372
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values
  kind: claim
  estimand: never_rmse_field
  width: 0.6452
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: never_rmse_field_mean
  width: 1.4713999999999998
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: never_rmse_largest
  width: 0.1358
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: never_rmse_largest_mean
  width: 7.1117
  margin: 1.84
  seeds: 449
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values
  kind: claim
  estimand: never_rmse_largest_field
  width: 0.6452
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 1.6214
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values
  kind: claim
  estimand: handshake
  width: 0.003177883
  margin: 0.0005
  seeds: 1212
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values
  kind: claim
  estimand: successful_trend
  width: 0.011022
  margin: 0.01
  seeds: 37
  first_stage_verdict: direction holds
  within_cap: true
- point: reads_values
  kind: claim
  estimand: attempted_trend
  width: 0.004319
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: action_load
  width: 5.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: action_successful
  width: 4.1727
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: action_rmse_mean
  width: 17.8465
  margin: 1.84
  seeds: 2823
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: action_rmse_field_mean
  width: 10.8399
  margin: 1.84
  seeds: 1042
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: reward_tradeoff_load
  width: 10.0
  margin: 10.0
  seeds: 31
  first_stage_verdict: contradicted
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.4024
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 26.8583
  margin: 1.84
  seeds: 6393
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 1.1
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 13.5473
  margin: 1.84
  seeds: 1627
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: ego_tradeoff_load
  width: 5.0
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.6745
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 27.9927
  margin: 1.84
  seeds: 6944
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 1.3909
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 12.4041
  margin: 1.84
  seeds: 1364
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.6745
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 27.3174
  margin: 1.84
  seeds: 6613
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 1.3909
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 15.019300000000001
  margin: 1.84
  seeds: 1999
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: never_rmse
  width: 58.505900000000004
  margin: 1.84
  seeds: 30331
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: never_rmse_mean
  width: 72.66929999999999
  margin: 1.84
  seeds: 46794
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: never_rmse_field
  width: 29.6263
  margin: 1.84
  seeds: 7778
  first_stage_verdict: direction holds
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: never_rmse_field_mean
  width: 59.928599999999996
  margin: 1.84
  seeds: 31824
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: never_rmse_largest
  width: 58.499300000000005
  margin: 1.84
  seeds: 30325
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: never_rmse_largest_mean
  width: 76.0226
  margin: 1.84
  seeds: 51212
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: never_rmse_largest_field
  width: 29.8696
  margin: 1.84
  seeds: 7906
  first_stage_verdict: direction holds
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 60.477799999999995
  margin: 1.84
  seeds: 32410
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: handshake
  width: 0.022972876
  margin: 0.0005
  seeds: 63331
  first_stage_verdict: inconclusive
  within_cap: false
- point: reads_values_l40
  kind: claim
  estimand: successful_trend
  width: 0.007657999999999998
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: reads_values_l40
  kind: claim
  estimand: attempted_trend
  width: 0.004987999999999999
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: matched
  kind: claim
  estimand: action_load
  width: 7.5
  margin: 10.0
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: matched
  kind: claim
  estimand: action_successful
  width: 6.071400000000001
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: action_rmse_mean
  width: 0.43489999999999995
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: action_rmse_field_mean
  width: 0.4846
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: reward_tradeoff_load
  width: 8.75
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: matched
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 1.286
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 0.8027
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: ego_tradeoff_load
  width: 8.75
  margin: 10.0
  seeds: 30
  first_stage_verdict: contradicted
  within_cap: true
- point: matched
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 1.2042
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 0.8798
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 1.3707
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 0.8037
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: never_rmse
  width: 10.9923
  margin: 1.84
  seeds: 1071
  first_stage_verdict: direction holds
  within_cap: false
- point: matched
  kind: claim
  estimand: never_rmse_mean
  width: 17.2453
  margin: 1.84
  seeds: 2636
  first_stage_verdict: direction holds
  within_cap: false
- point: matched
  kind: claim
  estimand: never_rmse_field
  width: 3.8499000000000003
  margin: 1.84
  seeds: 132
  first_stage_verdict: direction holds
  within_cap: true
- point: matched
  kind: claim
  estimand: never_rmse_field_mean
  width: 4.0213
  margin: 1.84
  seeds: 144
  first_stage_verdict: direction holds
  within_cap: true
- point: matched
  kind: claim
  estimand: never_rmse_largest
  width: 10.9923
  margin: 1.84
  seeds: 1071
  first_stage_verdict: direction holds
  within_cap: false
- point: matched
  kind: claim
  estimand: never_rmse_largest_mean
  width: 17.1676
  margin: 1.84
  seeds: 2612
  first_stage_verdict: direction holds
  within_cap: false
- point: matched
  kind: claim
  estimand: never_rmse_largest_field
  width: 3.8499000000000003
  margin: 1.84
  seeds: 132
  first_stage_verdict: direction holds
  within_cap: true
- point: matched
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 3.7964999999999995
  margin: 1.84
  seeds: 128
  first_stage_verdict: direction holds
  within_cap: true
- point: matched
  kind: claim
  estimand: handshake
  width: 0.000490493
  margin: 0.0005
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: matched
  kind: claim
  estimand: successful_trend
  width: 0.007997999999999998
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: matched
  kind: claim
  estimand: attempted_trend
  width: 0.006374
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: team_matched
  kind: claim
  estimand: action_load
  width: 10.0
  margin: 10.0
  seeds: 31
  first_stage_verdict: direction holds
  within_cap: true
- point: team_matched
  kind: claim
  estimand: action_successful
  width: 6.9648
  margin: 10.0
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: team_matched
  kind: claim
  estimand: action_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: team_matched
  kind: claim
  estimand: action_rmse_mean
  width: 14.499400000000001
  margin: 1.84
  seeds: 1863
  first_stage_verdict: inconclusive
  within_cap: false
- point: team_matched
  kind: claim
  estimand: action_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: team_matched
  kind: claim
  estimand: action_rmse_field_mean
  width: 5.8277
  margin: 1.84
  seeds: 301
  first_stage_verdict: inconclusive
  within_cap: false
- point: team_matched
  kind: claim
  estimand: reward_tradeoff_load
  width: 13.75
  margin: 10.0
  seeds: 57
  first_stage_verdict: inconclusive
  within_cap: true
- point: team_matched
  kind: claim
  estimand: reward_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: team_matched
  kind: claim
  estimand: reward_tradeoff_rmse_mean
  width: 14.440900000000001
  margin: 1.84
  seeds: 1848
  first_stage_verdict: inconclusive
  within_cap: false
- point: team_matched
  kind: claim
  estimand: reward_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: team_matched
  kind: claim
  estimand: reward_tradeoff_rmse_field_mean
  width: 10.6122
  margin: 1.84
  seeds: 998
  first_stage_verdict: inconclusive
  within_cap: false
- point: team_matched
  kind: claim
  estimand: ego_tradeoff_load
  width: 10.0
  margin: 10.0
  seeds: 31
  first_stage_verdict: contradicted
  within_cap: true
- point: team_matched
  kind: claim
  estimand: ego_tradeoff_rmse
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: team_matched
  kind: claim
  estimand: ego_tradeoff_rmse_mean
  width: 24.9798
  margin: 1.84
  seeds: 5530
  first_stage_verdict: inconclusive
  within_cap: false
- point: team_matched
  kind: claim
  estimand: ego_tradeoff_rmse_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: team_matched
  kind: claim
  estimand: ego_tradeoff_rmse_field_mean
  width: 11.047999999999998
  margin: 1.84
  seeds: 1082
  first_stage_verdict: inconclusive
  within_cap: false
- point: team_matched
  kind: claim
  estimand: ego_tradeoff_below_reward
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: team_matched
  kind: claim
  estimand: ego_tradeoff_below_reward_mean
  width: 18.3792
  margin: 1.84
  seeds: 2994
  first_stage_verdict: inconclusive
  within_cap: false
- point: team_matched
  kind: claim
  estimand: ego_tradeoff_below_reward_field
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: team_matched
  kind: claim
  estimand: ego_tradeoff_below_reward_field_mean
  width: 14.4209
  margin: 1.84
  seeds: 1843
  first_stage_verdict: inconclusive
  within_cap: false
- point: team_matched
  kind: claim
  estimand: never_rmse
  width: 107.58860000000001
  margin: 1.84
  seeds: 102570
  first_stage_verdict: matched by construction
  within_cap: false
- point: team_matched
  kind: claim
  estimand: never_rmse_mean
  width: 112.9653
  margin: 1.84
  seeds: 113078
  first_stage_verdict: reproduced
  within_cap: false
- point: team_matched
  kind: claim
  estimand: never_rmse_field
  width: 90.137
  margin: 1.84
  seeds: 71994
  first_stage_verdict: direction holds
  within_cap: false
- point: team_matched
  kind: claim
  estimand: never_rmse_field_mean
  width: 58.509600000000006
  margin: 1.84
  seeds: 30335
  first_stage_verdict: direction holds
  within_cap: false
- point: team_matched
  kind: claim
  estimand: never_rmse_largest
  width: 107.58860000000001
  margin: 1.84
  seeds: 102570
  first_stage_verdict: reproduced
  within_cap: false
- point: team_matched
  kind: claim
  estimand: never_rmse_largest_mean
  width: 106.02340000000001
  margin: 1.84
  seeds: 99607
  first_stage_verdict: reproduced
  within_cap: false
- point: team_matched
  kind: claim
  estimand: never_rmse_largest_field
  width: 90.137
  margin: 1.84
  seeds: 71994
  first_stage_verdict: direction holds
  within_cap: false
- point: team_matched
  kind: claim
  estimand: never_rmse_largest_field_mean
  width: 56.0651
  margin: 1.84
  seeds: 27853
  first_stage_verdict: direction holds
  within_cap: false
- point: team_matched
  kind: claim
  estimand: handshake
  width: 0.032397205
  margin: 0.0005
  seeds: 125950
  first_stage_verdict: inconclusive
  within_cap: false
- point: team_matched
  kind: claim
  estimand: successful_trend
  width: 0.007601000000000004
  margin: 0.01
  seeds: 30
  first_stage_verdict: direction holds
  within_cap: true
- point: team_matched
  kind: claim
  estimand: attempted_trend
  width: 0.009242
  margin: 0.01
  seeds: 30
  first_stage_verdict: negligible
  within_cap: true
- point: default
  kind: frontier
  estimand: action_vs_distance_rmse_change_pct
  width: 0.0
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: action_vs_random_rmse_change_pct
  width: 0.065
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: ego_reward_vs_distance_rmse_change_pct
  width: 0.761
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: ego_reward_vs_random_rmse_change_pct
  width: 0.79
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: reward_vs_distance_rmse_change_pct
  width: 0.0689
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: reward_vs_random_rmse_change_pct
  width: 0.2404
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: action_vs_distance_rmse_mean_change_pct
  width: 0.8266
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: action_vs_random_rmse_mean_change_pct
  width: 6.248900000000001
  margin: 1.84
  seeds: 347
  first_stage_verdict: undecided
  within_cap: false
- point: default
  kind: frontier
  estimand: ego_reward_vs_distance_rmse_mean_change_pct
  width: 2.1525
  margin: 1.84
  seeds: 42
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: ego_reward_vs_random_rmse_mean_change_pct
  width: 4.4788
  margin: 1.84
  seeds: 178
  first_stage_verdict: undecided
  within_cap: false
- point: default
  kind: frontier
  estimand: reward_vs_distance_rmse_mean_change_pct
  width: 3.1324
  margin: 1.84
  seeds: 87
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: reward_vs_random_rmse_mean_change_pct
  width: 4.166399999999999
  margin: 1.84
  seeds: 154
  first_stage_verdict: undecided
  within_cap: false
- point: default
  kind: frontier
  estimand: action_vs_distance_field_rmse_change_pct
  width: 0.0042
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: action_vs_random_field_rmse_change_pct
  width: 0.49509999999999993
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: ego_reward_vs_distance_field_rmse_change_pct
  width: 0.7787
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: ego_reward_vs_random_field_rmse_change_pct
  width: 0.5319
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: reward_vs_distance_field_rmse_change_pct
  width: 0.3357
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: reward_vs_random_field_rmse_change_pct
  width: 0.5682999999999999
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: action_vs_distance_field_rmse_mean_change_pct
  width: 0.1828
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: action_vs_random_field_rmse_mean_change_pct
  width: 1.0068
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: ego_reward_vs_distance_field_rmse_mean_change_pct
  width: 0.6249
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: ego_reward_vs_random_field_rmse_mean_change_pct
  width: 0.7802
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: reward_vs_distance_field_rmse_mean_change_pct
  width: 0.7827000000000001
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: default
  kind: frontier
  estimand: reward_vs_random_field_rmse_mean_change_pct
  width: 0.8505
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: action_vs_distance_rmse_change_pct
  width: 0.0008
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: action_vs_random_rmse_change_pct
  width: 0.2083
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: ego_reward_vs_distance_rmse_change_pct
  width: 0.4021
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: ego_reward_vs_random_rmse_change_pct
  width: 1.1059
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: reward_vs_distance_rmse_change_pct
  width: 0.0416
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: reward_vs_random_rmse_change_pct
  width: 0.8449
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: action_vs_distance_rmse_mean_change_pct
  width: 1.1602999999999999
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: action_vs_random_rmse_mean_change_pct
  width: 3.0061
  margin: 1.84
  seeds: 81
  first_stage_verdict: better
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: ego_reward_vs_distance_rmse_mean_change_pct
  width: 2.3792
  margin: 1.84
  seeds: 51
  first_stage_verdict: undecided
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: ego_reward_vs_random_rmse_mean_change_pct
  width: 3.1482
  margin: 1.84
  seeds: 88
  first_stage_verdict: undecided
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: reward_vs_distance_rmse_mean_change_pct
  width: 2.4465
  margin: 1.84
  seeds: 54
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: reward_vs_random_rmse_mean_change_pct
  width: 3.421
  margin: 1.84
  seeds: 104
  first_stage_verdict: undecided
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: action_vs_distance_field_rmse_change_pct
  width: 0.0175
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: action_vs_random_field_rmse_change_pct
  width: 0.24629999999999996
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: ego_reward_vs_distance_field_rmse_change_pct
  width: 0.14250000000000002
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: ego_reward_vs_random_field_rmse_change_pct
  width: 0.2609
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: reward_vs_distance_field_rmse_change_pct
  width: 0.1336
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: reward_vs_random_field_rmse_change_pct
  width: 0.2953
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: action_vs_distance_field_rmse_mean_change_pct
  width: 0.1582
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: action_vs_random_field_rmse_mean_change_pct
  width: 0.4819
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: ego_reward_vs_distance_field_rmse_mean_change_pct
  width: 0.30090000000000006
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: ego_reward_vs_random_field_rmse_mean_change_pct
  width: 0.37110000000000004
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: reward_vs_distance_field_rmse_mean_change_pct
  width: 0.3699
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: jasper_reservoir
  kind: frontier
  estimand: reward_vs_random_field_rmse_mean_change_pct
  width: 0.4515
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: team_matched
  kind: frontier
  estimand: action_vs_distance_rmse_change_pct
  width: 1.1149
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: team_matched
  kind: frontier
  estimand: action_vs_random_rmse_change_pct
  width: 6.7356
  margin: 1.84
  seeds: 403
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_distance_rmse_change_pct
  width: 19.173000000000002
  margin: 1.84
  seeds: 3258
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_random_rmse_change_pct
  width: 18.3572
  margin: 1.84
  seeds: 2987
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_distance_rmse_change_pct
  width: 18.497500000000002
  margin: 1.84
  seeds: 3032
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_random_rmse_change_pct
  width: 17.1145
  margin: 1.84
  seeds: 2596
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: action_vs_distance_rmse_mean_change_pct
  width: 19.233
  margin: 1.84
  seeds: 3278
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: action_vs_random_rmse_mean_change_pct
  width: 31.432299999999998
  margin: 1.84
  seeds: 8755
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_distance_rmse_mean_change_pct
  width: 25.433699999999998
  margin: 1.84
  seeds: 5732
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_random_rmse_mean_change_pct
  width: 28.4148
  margin: 1.84
  seeds: 7155
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_distance_rmse_mean_change_pct
  width: 30.037599999999998
  margin: 1.84
  seeds: 7995
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_random_rmse_mean_change_pct
  width: 29.209
  margin: 1.84
  seeds: 7560
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: action_vs_distance_field_rmse_change_pct
  width: 0.2365
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: team_matched
  kind: frontier
  estimand: action_vs_random_field_rmse_change_pct
  width: 8.5378
  margin: 1.84
  seeds: 646
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_distance_field_rmse_change_pct
  width: 12.162700000000001
  margin: 1.84
  seeds: 1311
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_random_field_rmse_change_pct
  width: 21.209600000000002
  margin: 1.84
  seeds: 3987
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_distance_field_rmse_change_pct
  width: 9.083400000000001
  margin: 1.84
  seeds: 732
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_random_field_rmse_change_pct
  width: 14.0204
  margin: 1.84
  seeds: 1742
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: action_vs_distance_field_rmse_mean_change_pct
  width: 9.187999999999999
  margin: 1.84
  seeds: 749
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: action_vs_random_field_rmse_mean_change_pct
  width: 15.8897
  margin: 1.84
  seeds: 2238
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_distance_field_rmse_mean_change_pct
  width: 16.899
  margin: 1.84
  seeds: 2531
  first_stage_verdict: worse
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_random_field_rmse_mean_change_pct
  width: 16.957
  margin: 1.84
  seeds: 2548
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_distance_field_rmse_mean_change_pct
  width: 16.5877
  margin: 1.84
  seeds: 2439
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_random_field_rmse_mean_change_pct
  width: 16.7439
  margin: 1.84
  seeds: 2485
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_distance_rmse_change_pct
  width: 0.5138
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: gp_l40
  kind: frontier
  estimand: action_vs_random_rmse_change_pct
  width: 10.6456
  margin: 1.84
  seeds: 1005
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_distance_rmse_change_pct
  width: 26.714
  margin: 1.84
  seeds: 6324
  first_stage_verdict: worse
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_random_rmse_change_pct
  width: 28.1702
  margin: 1.84
  seeds: 7032
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_distance_rmse_change_pct
  width: 5.2442
  margin: 1.84
  seeds: 244
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_random_rmse_change_pct
  width: 27.134800000000002
  margin: 1.84
  seeds: 6525
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_distance_rmse_mean_change_pct
  width: 20.9511
  margin: 1.84
  seeds: 3890
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_random_rmse_mean_change_pct
  width: 37.943200000000004
  margin: 1.84
  seeds: 12758
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_distance_rmse_mean_change_pct
  width: 45.181200000000004
  margin: 1.84
  seeds: 18089
  first_stage_verdict: worse
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_random_rmse_mean_change_pct
  width: 39.5092
  margin: 1.84
  seeds: 13832
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_distance_rmse_mean_change_pct
  width: 33.1074
  margin: 1.84
  seeds: 9713
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_random_rmse_mean_change_pct
  width: 34.5479
  margin: 1.84
  seeds: 10577
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_distance_field_rmse_change_pct
  width: 2.4281
  margin: 1.84
  seeds: 53
  first_stage_verdict: undecided
  within_cap: true
- point: gp_l40
  kind: frontier
  estimand: action_vs_random_field_rmse_change_pct
  width: 7.0283
  margin: 1.84
  seeds: 438
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_distance_field_rmse_change_pct
  width: 13.8328
  margin: 1.84
  seeds: 1696
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_random_field_rmse_change_pct
  width: 14.6586
  margin: 1.84
  seeds: 1905
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_distance_field_rmse_change_pct
  width: 7.7689
  margin: 1.84
  seeds: 535
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_random_field_rmse_change_pct
  width: 14.668000000000001
  margin: 1.84
  seeds: 1907
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_distance_field_rmse_mean_change_pct
  width: 7.0865
  margin: 1.84
  seeds: 445
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_random_field_rmse_mean_change_pct
  width: 19.274099999999997
  margin: 1.84
  seeds: 3292
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_distance_field_rmse_mean_change_pct
  width: 18.4947
  margin: 1.84
  seeds: 3031
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_random_field_rmse_mean_change_pct
  width: 19.0316
  margin: 1.84
  seeds: 3210
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_distance_field_rmse_mean_change_pct
  width: 14.5748
  margin: 1.84
  seeds: 1883
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_random_field_rmse_mean_change_pct
  width: 23.7553
  margin: 1.84
  seeds: 5001
  first_stage_verdict: undecided
  within_cap: false
selected_points:
- team_matched
- gp_l40
- reads_values_l40
- per_teammate_u
- own_run_calibration
- radius_cells
- gp_l20
- gp_zero_mean
- default
- jasper_reservoir
- per_set_thresholds
- gp_l10
- patch_5m
- reads_values
- patch_40m
- lake_mask
- patch_20m
- matched
- fixed_thresholds
pending: {}
