# The second stage of seeds, written by `msgutil plan-seeds` from the first stage's CI widths
# under results/study (docs/interpretations.md, "Second stage of seeds"); it runs where
# study.second_stage.plan names this file.
# Only at team_matched, gp_l40; every other point keeps study.seeds.
rule: fewest seeds at which the 95% CI (or the widest gap) would be narrower than
  its margin
cap: 150
first_stage_seeds: 30
points:
  gp_l40: 105
  team_matched: 126
frontier:
  team_matched: 126
  gp_l40: 105
estimands:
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
- point: team_matched
  kind: frontier
  estimand: action_vs_distance_rmse_change_pct
  width: 3.7596
  margin: 1.84
  seeds: 126
  first_stage_verdict: undecided
  within_cap: true
- point: team_matched
  kind: frontier
  estimand: action_vs_random_rmse_change_pct
  width: 30.7507
  margin: 1.84
  seeds: 8380
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_distance_rmse_change_pct
  width: 204.2288
  margin: 1.84
  seeds: 369590
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_random_rmse_change_pct
  width: 163.2545
  margin: 1.84
  seeds: 236166
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_distance_rmse_change_pct
  width: 51.8557
  margin: 1.84
  seeds: 23828
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_random_rmse_change_pct
  width: 124.9795
  margin: 1.84
  seeds: 138409
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: action_vs_distance_rmse_mean_change_pct
  width: 40.3107
  margin: 1.84
  seeds: 14399
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: action_vs_random_rmse_mean_change_pct
  width: 73.6233
  margin: 1.84
  seeds: 48031
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_distance_rmse_mean_change_pct
  width: 217.55
  margin: 1.84
  seeds: 419377
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_random_rmse_mean_change_pct
  width: 190.7543
  margin: 1.84
  seeds: 322430
  first_stage_verdict: better
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_distance_rmse_mean_change_pct
  width: 78.8035
  margin: 1.84
  seeds: 55028
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_random_rmse_mean_change_pct
  width: 100.6195
  margin: 1.84
  seeds: 89712
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: action_vs_distance_field_rmse_change_pct
  width: 0.6447
  margin: 1.84
  seeds: 30
  first_stage_verdict: equivalent
  within_cap: true
- point: team_matched
  kind: frontier
  estimand: action_vs_random_field_rmse_change_pct
  width: 28.9591
  margin: 1.84
  seeds: 7432
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_distance_field_rmse_change_pct
  width: 165.3902
  margin: 1.84
  seeds: 242385
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_random_field_rmse_change_pct
  width: 152.9473
  margin: 1.84
  seeds: 207286
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_distance_field_rmse_change_pct
  width: 35.7638
  margin: 1.84
  seeds: 11334
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_random_field_rmse_change_pct
  width: 93.5793
  margin: 1.84
  seeds: 77598
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: action_vs_distance_field_rmse_mean_change_pct
  width: 19.0857
  margin: 1.84
  seeds: 3228
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: action_vs_random_field_rmse_mean_change_pct
  width: 37.6413
  margin: 1.84
  seeds: 12555
  first_stage_verdict: better
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_distance_field_rmse_mean_change_pct
  width: 110.5283
  margin: 1.84
  seeds: 108252
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: ego_reward_vs_random_field_rmse_mean_change_pct
  width: 111.9499
  margin: 1.84
  seeds: 111054
  first_stage_verdict: better
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_distance_field_rmse_mean_change_pct
  width: 46.5142
  margin: 1.84
  seeds: 19172
  first_stage_verdict: undecided
  within_cap: false
- point: team_matched
  kind: frontier
  estimand: reward_vs_random_field_rmse_mean_change_pct
  width: 77.1959
  margin: 1.84
  seeds: 52805
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_distance_rmse_change_pct
  width: 3.4296
  margin: 1.84
  seeds: 105
  first_stage_verdict: undecided
  within_cap: true
- point: gp_l40
  kind: frontier
  estimand: action_vs_random_rmse_change_pct
  width: 32.8491
  margin: 1.84
  seeds: 9562
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_distance_rmse_change_pct
  width: 237.1478
  margin: 1.84
  seeds: 498338
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_random_rmse_change_pct
  width: 220.8967
  margin: 1.84
  seeds: 432379
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_distance_rmse_change_pct
  width: 26.0
  margin: 1.84
  seeds: 5991
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_random_rmse_change_pct
  width: 147.6274
  margin: 1.84
  seeds: 193117
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_distance_rmse_mean_change_pct
  width: 53.7355
  margin: 1.84
  seeds: 25587
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_random_rmse_mean_change_pct
  width: 95.4062
  margin: 1.84
  seeds: 80657
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_distance_rmse_mean_change_pct
  width: 245.1468
  margin: 1.84
  seeds: 532523
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_random_rmse_mean_change_pct
  width: 237.7915
  margin: 1.84
  seeds: 501047
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_distance_rmse_mean_change_pct
  width: 86.8533
  margin: 1.84
  seeds: 66844
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_random_rmse_mean_change_pct
  width: 193.2837
  margin: 1.84
  seeds: 331037
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_distance_field_rmse_change_pct
  width: 14.202
  margin: 1.84
  seeds: 1788
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_random_field_rmse_change_pct
  width: 35.5129
  margin: 1.84
  seeds: 11176
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_distance_field_rmse_change_pct
  width: 112.2678
  margin: 1.84
  seeds: 111686
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_random_field_rmse_change_pct
  width: 111.3548
  margin: 1.84
  seeds: 109877
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_distance_field_rmse_change_pct
  width: 29.5108
  margin: 1.84
  seeds: 7717
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_random_field_rmse_change_pct
  width: 107.3589
  margin: 1.84
  seeds: 102132
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_distance_field_rmse_mean_change_pct
  width: 19.1987
  margin: 1.84
  seeds: 3267
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: action_vs_random_field_rmse_mean_change_pct
  width: 43.133
  margin: 1.84
  seeds: 16486
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_distance_field_rmse_mean_change_pct
  width: 101.3007
  margin: 1.84
  seeds: 90931
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: ego_reward_vs_random_field_rmse_mean_change_pct
  width: 100.7551
  margin: 1.84
  seeds: 89954
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_distance_field_rmse_mean_change_pct
  width: 45.396
  margin: 1.84
  seeds: 18261
  first_stage_verdict: undecided
  within_cap: false
- point: gp_l40
  kind: frontier
  estimand: reward_vs_random_field_rmse_mean_change_pct
  width: 93.3499
  margin: 1.84
  seeds: 77218
  first_stage_verdict: undecided
  within_cap: false
selected_points:
- team_matched
- gp_l40
