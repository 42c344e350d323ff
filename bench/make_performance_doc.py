#!/usr/bin/env python3
"""Writes doc/performance.md from the benchmark results in bench/results/ (CSV, PNG, and the
.meta.json that records date, command and machine of each) and the interpretation written by
hand in bench/notes/<study>.md. Run it after any study:

    /usr/bin/python3 bench/make_performance_doc.py
"""
import json
import os

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "bench", "results")
NOTES = os.path.join(ROOT, "bench", "notes")

# (study, title, csv, columns shown (None: all), figure)
STUDIES = [
    ("timestep_study", "1. Time step: accuracy and stability of each contact law", "timestep_study.csv",
     ["model", "target", "steps_per_tc", "restitution_error", "work_error", "bond_work_error", "peak_overlap_error", "failed",
      "dt_over_hertz"], "timestep_study.png"),
    ("model_cost", "2. Cost of each model in the same packing", "model_cost.csv", None, "model_cost.png"),
    ("sector_cost", "3a. Periodic sectors against the full ring (cost and observables)", "sector_cost.csv",
     ["sector_deg", "nprocs", "grains", "shear_steps", "shear_s", "cost_vs_full", "us_per_grain_step",
      "grain_step_cost_vs_full", "mu_m_origin", "mu_m_origin_err"], "sector_cost.png"),
    ("sector_cost_short", "3b. Seam overhead: short shear runs on 1 and 2 ranks", "sector_cost_short.csv", None, None),
    ("scene_fidelity", "3c. Scene size against fidelity", "scene_fidelity.csv", None, "scene_fidelity.png"),
    ("postproc_throughput", "4. Post-processing throughput", "postproc_throughput.csv", None,
     "postproc_throughput.png"),
    ("postproc_reading", "4b. Post-processing: text dumps, read and end to end", "postproc_reading.csv", None, None),
    ("wall_range_cost", "5. Dry walls and the bond range: neighbour lists and cost", "wall_range_cost.csv", None,
     "wall_range_cost.png"),
    ("event_correction_cost", "6. What the event correction costs", "event_correction_cost.csv", None, None),
    ("cg_width_study", "7. Coarse-graining width: the plateau", "cg_width_study.csv",
     ["kernel", "width_per_d", "spacing_m", "R_c_0.25H", "R_c_0.50H", "R_c_0.75H", "W_0.25H", "W_0.50H", "W_0.75H",
      "mu_m", "mu_m_err", "c", "c_err", "n_cells", "solid_fraction_bulk"], "cg_width_study.png"),
    ("shear_speed", "8. The shear stage against LIGGGHTS' own dry loop", "shear_speed_ratios.csv", None,
     "shear_speed.png"),
    ("shear_speed_profile", "8b. Where the shear stage's time goes (perf, dry, one rank)", "shear_speed_profile.csv",
     None, None),
    ("shear_speed_paper", "8c. The same at the paper's scale (37,000 grains)", "shear_speed_paper_ratios.csv", None,
     "shear_speed_paper.png"),
    ("shear_speed_paper_profile", "8d. Where the paper quarter's shear time goes (perf, dry, 2 ranks, in the run)",
     "shear_speed_paper_profile.csv", None, None),
    ("shear_speed_paper_willett_profile",
     "8e. The same for Willett 42 nl (perf, 2 ranks, in the paper series' run)",
     "shear_speed_paper_willett_profile.csv", None, None),
    ("shear_speed_paper_blocks_profile",
     "8f. The same with the fused loop's SIMD blocks and two mesh walls (perf, dry, 2 ranks, in the run)",
     "shear_speed_paper_blocks_profile.csv", None, None),
    ("shear_speed_paper_skin_profile",
     "8g. The same with the dry model's skin of 0.5 r_max (perf, dry, 2 ranks, in the run, AMD EPYC)",
     "shear_speed_paper_skin_profile.csv", None, None),
    ("shear_speed_paper_willett_skin_profile",
     "8h. The same for Willett 42 nl (perf, 2 ranks, in the run, AMD EPYC)",
     "shear_speed_paper_willett_skin_profile.csv", None, None),
    ("migration_cost", "9. Liquid migration against fixed-volume Willett bridges", "migration_cost.csv",
     ["config", "nprocs", "seconds", "ratio_median", "ratio_min", "ratio_max", "neighbours_per_grain",
      "us_per_grain_step", "contacts_at_end"], "migration_cost.png"),
    ("same_physics_timestep_25_vs_deck", "10. Time step t_c/25 against t_c/50: the demo series' observables",
     "same_physics_timestep_25_vs_deck.csv", None, None),
    ("balance_cost", "11. Slabs by grain count against slabs by measured work (paper quarter, 2 ranks)",
     "balance_cost.csv", None, None),
    ("balance_cost_blocks", "11b. The same with this session's deck and loop (paper quarter, 2 ranks, from restart files)",
     "balance_cost_blocks.csv", None, None),
    ("fill_step", "12. The filling's time step: packings at t_c/25 against t_c/50", "fill_step.csv", None, None),
    ("same_physics_fill25_dt25_vs_deck", "12b. Filling and shear at t_c/25 against both at t_c/50: the demo series",
     "same_physics_fill25_dt25_vs_deck.csv", None, None),
    ("same_physics_fill25_vs_fill50", "12c. The filling's step alone: the demo series sheared at t_c/25",
     "same_physics_fill25_vs_fill50.csv", None, None),
    ("fill_step_paper", "12d. The filling's step at the paper's scale (one seed)", "fill_step_paper.csv", None, None),
    ("same_physics_paper_dt25", "12e. Shear at t_c/25 against t_c/50 at the paper's scale (dry, one seed, same packing)",
     "same_physics_paper_dt25.csv", None, None),
    ("band_halves_paper_dt", "12f. The band over the two halves of each run's window (paper scene, dry)",
     "band_halves_paper_dt.csv", None, None),
    ("core_memory", "13. The two cores: memory latency and arithmetic, each alone and both busy", "core_memory.csv",
     None, None),
    ("paper_cost", "14. The paper scene end to end, against LIGGGHTS' own pair loop", "paper_cost.csv", None,
     "paper_cost.png"),
    ("same_physics_quarter_blocks", "14b. The quarter of row `quarterf` (SIMD-block loop, refilled on this VM) "
     "against the committed quarter run, judged by the sector's seed scatter", "same_physics_quarter_blocks.csv",
     None, None),
    ("same_physics_quarter_two_meshes", "14c. The quarter of row `quarterm` (two mesh walls, the loop of study 28, "
     "refilled) against the committed quarter run, judged by the sector's seed scatter",
     "same_physics_quarter_two_meshes.csv", None, None),
    ("same_physics_quarter_skin", "14d. The quarter of row `quarters` (the dry model's skin of 0.5 r_max, "
     "refilled) against the committed quarter run, judged by the sector's seed scatter",
     "same_physics_quarter_skin.csv", None, None),
    ("rank_scaling", "15. 1 -> 2 ranks and model against dry in steady shear (paper scene, from restart files)",
     "rank_scaling_ratios.csv", None, None),
    ("listed_pairs", "15b. The pairs a Willett run lists, against what its bridges need (paper scene)",
     "listed_pairs.csv", None, None),
    ("neighlist_cost", "16. fix neighlist/bonded: the Willett list cut to what its bridges need (paper scene, "
     "45 degree sector, from the settled packing)", "neighlist_cost_ratios.csv", None, None),
    ("neighlist_cost_demo", "16b. The same on the demo quarter in steady shear (from restart files)",
     "neighlist_cost_demo_ratios.csv", None, None),
    ("neighlist_cost_paper_shear", "16c. The same in the paper cell's steady shear (45 degree sector, from restart "
     "files)", "neighlist_cost_paper_shear_ratios.csv", None, None),
    ("same_physics_sector45", "17. The paper cell in a 45 degree sector against the quarter (dry, one seed each)",
     "same_physics_sector45.csv", None, None),
    ("same_physics_sector45_vs_dt50", "17b. The 45 degree sector against the quarter at t_c/50 (dry, one seed each)",
     "same_physics_sector45_vs_dt50.csv", None, None),
    ("same_physics_sector45_3seeds", "17c. Three dry seeds in the 45 degree sector against the quarter's one run",
     "same_physics_sector45_3seeds.csv", None, None),
    ("same_physics_sector45_3seeds_vs_dt50", "17d. The same against the quarter's run at t_c/50",
     "same_physics_sector45_3seeds_vs_dt50.csv", None, None),
    ("same_physics_sector45_fused_vs_3seeds", "17e. This session's dry run of the sector (fused loop, seed "
     "15485863 again) against the three seeds of 17c", "same_physics_sector45_fused_vs_3seeds.csv", None, None),
    ("series_throughput", "18. A series on two cores: one run on 2 ranks or two runs on 1 rank at once (paper cell, "
     "45 degree sector, steady shear)", "series_throughput_ratios.csv", None, None),
    ("work_count", "19. The work counted: instructions per grain-step, dry against Willett (callgrind, paper cell, "
     "45 degree sector, steady shear)", "work_count.csv", None, None),
    ("fused_loop_cost_demo", "20. The fused pair loop against LIGGGHTS' own (demo quarter, sheared from its "
     "settled packing)", "fused_loop_cost_demo_ratios.csv", None, None),
    ("fused_loop_cost_paper", "20b. The same in the paper cell's steady shear (45 degree sector, from restart "
     "files)", "fused_loop_cost_paper_ratios.csv", None, None),
    ("build_cost_willett_shortcuts", "21. A change that cut Willett's instructions by 8%, timed build against "
     "build (paper cell, 45 degree sector, steady shear, 2 ranks): not kept", "build_cost_willett_shortcuts_ratios.csv",
     None, None),
    ("build_cost_willett_shortcuts_1rank", "21b. The same on 1 rank", "build_cost_willett_shortcuts_1rank_ratios.csv",
     None, None),
    ("build_cost_contact_block", "22. The dry contacts in SIMD blocks against the per-pair fused loop (paper cell, "
     "45 degree sector, steady shear, 2 and 1 ranks)", "build_cost_contact_block_ratios.csv", None, None),
    ("build_cost_cohesion_blocks", "23. The cohesion models' contacts in the SIMD blocks too (demo quarter from rest, "
     "1 rank pinned to one core, fastest of 8 runs): kept for one copy of the contact law, no gain",
     "build_cost_cohesion_blocks_fastest.csv", None, None),
    ("build_cost_willett_lanes", "24. The Willett bridge's touching force in vector lanes (demo quarter from rest, "
     "1 rank pinned to one core, 8 rounds)", "build_cost_willett_lanes_ratios.csv", None, None),
    ("build_cost_session_demo", "25. Studies 23 and 24 together, demo quarter in steady shear (from restart "
     "files), 2 ranks", "build_cost_session_demo_fastest.csv", None, None),
    ("build_cost_session_demo_1rank", "25b. The same on 1 rank pinned to one core", "build_cost_session_demo_1rank_ratios.csv",
     None, None),
    ("build_cost_gap_lanes", "26. The Willett bridges on the gap in vector lanes, and the lanes vectorized (demo quarter "
     "in steady shear, 1 rank pinned to one core, fastest of 8 runs)", "build_cost_gap_lanes_fastest.csv", None, None),
    ("build_cost_vector512", "26b. The fused loop in 512-bit vectors against 256-bit (GCC's choice): not kept",
     "build_cost_vector512_fastest.csv", None, None),
    ("build_cost_two_meshes_16", "27. Two mesh walls, one per motion, against four (demo quarter in steady shear, 1 rank "
     "pinned to one core, fastest of 16 runs)", "build_cost_two_meshes_16_fastest.csv", None, None),
    ("same_physics_two_meshes", "27b. The two mesh walls' physics on 2 ranks (demo quarter, 3 seeds, same packings)",
     "same_physics_two_meshes.csv", None, None),
    ("build_cost_two_meshes_quarter", "27c. The same at the paper's scale (paper quarter in steady shear, 2 ranks)",
     "build_cost_two_meshes_quarter_ratios.csv", None, None),
    ("fill_step_12", "27d. The filling at t_c/12.5 against t_c/25 (demo quarter, 3 seeds): the packings",
     "fill_step_12.csv", None, None),
    ("same_physics_fill12", "27e. The same, sheared: not clearly the same physics, not adopted",
     "same_physics_fill12.csv", None, None),
    ("build_cost_dry_sweep", "28. Neighbour rows without row pointers, and dry's first sweep without branches (demo "
     "quarter in steady shear, 1 rank pinned to one core, fastest of 16 runs)", "build_cost_dry_sweep_fastest.csv",
     None, None),
    ("build_cost_paper_skin50", "29. The dry model's neighbour skin, 0.5 r_max against 0.15 (paper quarter in steady "
     "shear, 2 ranks)", "build_cost_paper_skin50_ratios.csv", None, None),
    ("build_cost_paper_skin35", "29b. The same at 0.35 r_max", "build_cost_paper_skin35_ratios.csv", None, None),
    ("build_cost_skin50", "29c. The skin on the demo quarter (1 rank pinned to one core, fastest of 8 runs)",
     "build_cost_skin50_fastest.csv", None, None),
    ("same_physics_skin_dry", "29d. The skin's physics (demo quarter, dry, 3 seeds, same packings, 2 ranks)",
     "same_physics_skin_dry.csv", None, None),
    ("build_cost_nve_gravity", "30. fix nve/sphere/gravity against nve/sphere with gravity (demo quarter in steady "
     "shear, 1 rank pinned to one core, fastest of 16 runs)", "build_cost_nve_gravity_fastest.csv", None, None),
    ("build_cost_paper_nve_gravity", "30b. The same in the paper quarter (2 ranks)",
     "build_cost_paper_nve_gravity_ratios.csv", None, None),
    ("build_cost_pass_functions", "31. The fused pass's steps as functions of their own (demo quarter in steady "
     "shear, 1 rank pinned to one core, fastest of 12 runs)", "build_cost_pass_functions_fastest.csv", None, None),
    ("build_cost_sorting_sweep", "31b. A first sweep that sorts a cohesive list's pairs by kind: slower, not kept",
     "build_cost_sorting_sweep_fastest.csv", None, None),
    ("build_cost_inner_list_paper", "32. Willett's inner list (fix neighlist/bonded inner_skin 0.15 r_max) in "
     "LIGGGHTS' list of 0.35 r_max, against 0.15 r_max without (paper quarter in steady shear, 2 ranks)",
     "build_cost_inner_list_paper_ratios.csv", None, None),
    ("build_cost_inner_list_demo", "32b. The same on the demo quarter (1 rank pinned to one core, fastest of 6 runs)",
     "build_cost_inner_list_demo_fastest.csv", None, None),
    ("same_physics_willett_skin35", "32c. Its physics (demo quarter, Willett 42 nl, 3 seeds, same packings, 2 ranks)",
     "same_physics_willett_skin35.csv", None, None),
    ("same_physics_willett_skin50", "32d. The same check at LIGGGHTS' skin 0.5 r_max: 3 sigma off, not adopted",
     "same_physics_willett_skin50.csv", None, None),
    ("build_cost_inner_list_local", "32e. The inner list's displacement test per rank against one collective test "
     "(paper quarter in steady shear, 2 ranks)", "build_cost_inner_list_local_ratios.csv", None, None),
    ("build_cost_flags_one_store", "33. A pair's contact flags in one store (demo quarter in steady shear, 1 rank "
     "pinned to one core, fastest of 12 runs)", "build_cost_flags_one_store_fastest.csv", None, None),
    ("build_cost_flags_one_store_paper", "33b. The same in the paper quarter (2 ranks)",
     "build_cost_flags_one_store_paper_ratios.csv", None, None),
    ("build_cost_session_paper", "34. This session's changes together against the last session's (paper quarter "
     "in steady shear, 2 ranks)", "build_cost_session_paper_ratios.csv", None, None),
    ("build_cost_session_demo_31_33", "34b. The same on the demo quarter (1 rank pinned to one core, fastest of 12 "
     "runs)", "build_cost_session_demo_31_33_fastest.csv", None, None),
    ("build_cost_ranks_session", "34c. 1 -> 2 ranks with this session's build (paper quarter in steady shear)",
     "build_cost_ranks_session.csv", ["model", "nprocs", "round", "build", "seconds", "grain_steps_per_s"], None),
    ("profile_paper_session", "34d. Where Willett's extra time goes in the paper quarter (2 ranks, perf samples "
     "grouped)", "profile_paper_session.csv", None, None),
    ("build_cost_one_loop_paper", "35. Willett's touching pairs in one loop: normal lane, bridge, tangential lane "
     "(paper quarter in steady shear, 2 ranks)", "build_cost_one_loop_paper_ratios.csv", None, None),
    ("build_cost_one_loop_demo", "35b. The same on the demo quarter (1 rank pinned to one core, 8 rounds)",
     "build_cost_one_loop_demo_ratios.csv", None, None),
    ("profile_phases_paper", "35c. The pair loop phase by phase (paper quarter, 2 ranks, perf samples)",
     "profile_phases_paper.csv", None, None),
    ("tried_session35", "35d. Tried and not kept (paper quarter in steady shear, 2 ranks)", "tried_session35.csv",
     None, None),
    ("history_size_dry", "35e. The contact history's size: dry with Willett's 7 doubles per pair against its 3 "
     "(paper quarter, 2 ranks)", "history_size_dry.csv", None, None),
    ("build_cost_inner_skin10_paper", "35f. Willett's inner list at 0.10 r_max against 0.15 (paper quarter in steady "
     "shear, 2 ranks, 6 rounds)", "build_cost_inner_skin10_paper_ratios.csv", None, None),
    ("cache_sim_paper", "36. Willett's pair loop against dry's in a cache and branch simulator (paper quarter, "
     "2 ranks, cachegrind)", "cache_sim_paper.csv",
     ["label", "part", "steps", "Ir_per_step", "D1mr_per_step", "DLmr_per_step", "D1mw_per_step", "Bcm_per_step",
      "Ir_over_dry", "D1mr_over_dry", "DLmr_over_dry", "Bcm_over_dry"], None),
    ("tried_session36", "36b. Tried and not kept (paper quarter in steady shear, 2 ranks)", "tried_session36.csv",
     None, None),
    ("shear_speed_s36", "36c. Study 8 again with this session's build: the demo quarter's shear stage against "
     "LIGGGHTS' own dry loop", "shear_speed_s36_ratios.csv", None, "shear_speed_s36.png"),
    ("ranks36", "36d. 1 -> 2 ranks with this session's build (paper quarter in steady shear)", "ranks36.csv",
     ["model", "nprocs", "round", "build", "seconds", "grain_steps_per_s"], None),
    ("shear_speed_paper_s37", "37. Study 8c again: the paper quarter's shear stage from rest against LIGGGHTS' own "
     "dry loop", "shear_speed_paper_s37_ratios.csv", None, "shear_speed_paper_s37.png"),
    ("build_cost_grouped_forces", "37b. A cohesive block's forces grouped (gap pairs, then contacts) instead of in "
     "the list's order (paper quarter in steady shear, 2 ranks)", "build_cost_grouped_forces_ratios.csv", None, None),
    ("same_physics_willett_grouped_forces", "37c. The grouped forces' physics: the demo series, Willett 42 nl, "
     "3 seeds", "same_physics_willett_grouped_forces.csv", None, None),
    ("tried_session37", "37d. Tried and not kept (paper quarter in steady shear, 2 ranks)", "tried_session37.csv",
     None, None),
    ("same_physics_paper_willett_grouped", "37e. The grouped forces at the paper's scale: one Willett run against "
     "the list's order on the same packing", "same_physics_paper_willett_grouped.csv", None, None),
    ("same_physics_linear_irreversible_grouped_forces", "37f. The grouped forces' physics for linear/irreversible: "
     "the demo series, 3 seeds", "same_physics_linear_irreversible_grouped_forces.csv", None, None),
    ("step_breakdown_paper", "38. What a step is made of: LIGGGHTS' timing table, dry against Willett 42 nl "
     "(paper quarter in steady shear, 2 ranks)", "step_breakdown_paper.csv", None, None),
    ("tried_session38", "38a. Tried and not kept: Willett's walk (paper quarter in steady shear, 2 ranks)",
     "tried_session38.csv", None, None),
    ("same_physics_paper_willett_grouped_3seeds", "38b. The grouped forces at the paper's scale judged by "
     "three seeds' scatter (Willett 42 nl)", "same_physics_paper_willett_grouped_3seeds.csv", None, None),
    ("same_physics_paper_willett_list_order_s3", "38c. The grouped forces against the list's order on the "
     "paper's third seed (Willett 42 nl)", "same_physics_paper_willett_list_order_s3.csv", None, None),
    ("build_cost_inner_budget", "39. Each grain's share of the inner skin from its speed: Willett's inner list "
     "at 0.03 r_max with inner_steps 300 against 0.10 r_max (paper quarter in steady shear, 2 ranks)",
     "build_cost_inner_budget_ratios.csv", None, None),
    ("inner_share_counts", "39b. What the inner list holds and how often it is made, by inner skin and "
     "inner_steps (paper quarter in steady shear, Willett 42 nl, 2 ranks)", "inner_share_counts.csv", None, None),
    ("tried_session39", "39c. Tried and not kept: other grains' rows, and dry with the inner list (paper quarter "
     "in steady shear, 2 ranks)", "tried_session39.csv", None, None),
    ("build_cost_inner_budget_late", "39d. Study 39 resumed late in the shear (t = 7.6 s): the inner shares and "
     "Willett over dry where the bridges on the gap have grown by half (paper quarter, 2 ranks)",
     "build_cost_inner_budget_late_ratios.csv", None, None),
    ("inner_share_counts_late", "39e. The counts of 39b at t = 7.6 s", "inner_share_counts_late.csv", None, None),
    ("build_cost_history4", "40. willett/capillary's contact history cut to its bridge's flag, the bridge's "
     "constants computed from the radii each step (paper quarter's shear from rest, 2 ranks)",
     "build_cost_history4_ratios.csv", None, None),
    ("perf_phases_late_history7", "40a. The pair loop phase by phase late in the shear (t = 7.6 s), before "
     "study 40: Willett waits on its contact history (paper quarter, 2 ranks, perf samples)",
     "perf_phases_late_history7.csv", None, None),
    ("build_cost_pad", "40b. What the history's length costs Willett: 3 unused values more a pair (paper "
     "quarter's shear from rest, 2 ranks)", "build_cost_pad_ratios.csv", None, None),
    ("tried_session40", "40c. Tried and not kept: huge pages, the history prefetched (paper quarter at "
     "t = 7.6 s, 2 ranks)", "tried_session40.csv", None, None),
    ("build_cost_history4_late", "40d. Study 40 late in the shear (t = 7.6 s), each build from its own run's "
     "restart file of the same state (paper quarter, 2 ranks)", "build_cost_history4_late_ratios.csv", None, None),
    ("build_cost_history4_late_more", "40e. Study 40d, 6 rounds more", "build_cost_history4_late_more_ratios.csv",
     None, None),
    ("build_cost_gap_forces_only", "41. A bridge on the gap adds no zero torques; the inner list's displacement "
     "test reads the positions as one block (paper quarter at t = 7.6 s, 2 ranks)",
     "build_cost_gap_forces_only_ratios.csv", None, None),
    ("build_cost_hugepages", "41a. The launcher asks for transparent huge pages (paper quarter at t = 7.6 s, "
     "2 ranks)", "build_cost_hugepages_ratios.csv", None, None),
    ("tried_session41", "41b. Tried and not kept: the touching pairs first, the pairs sorted by kind "
     "(paper quarter at t = 7.6 s, 2 ranks)", "tried_session41.csv", None, None),
    ("build_cost_touching_first_at_build", "42. fix neighlist/bonded puts each grain's contacts first in its row at "
     "every build (touching_first; paper quarter at t = 7.6 s, 2 ranks)", "build_cost_touching_first_at_build_ratios.csv",
     None, None),
    ("perf_phases_late_s42", "42a. The pair loop phase by phase late in the shear (t = 7.6 s), before study 42 "
     "(paper quarter, 2 ranks, perf samples)", "perf_phases_late_s42.csv", None, None),
    ("tried_session42", "42b. Tried and not kept: a sweep by kind within each grain, bonded pairs second, "
     "LIGGGHTS' skin 0.6 r_max (paper quarter at t = 7.6 s, 2 ranks)", "tried_session42.csv", None, None),
    ("same_physics_paper_willett_touching_first", "42c. Study 42 at the paper's scale: Willett 42 nl with "
     "touching_first against LIGGGHTS' order on the same packing, judged by three seeds' scatter",
     "same_physics_paper_willett_touching_first.csv", None, None),
    ("seed_scatter_paper_willett_6seeds", "43. The yardstick widened: Willett 42 nl at the paper's scale on six seeds",
     "seed_scatter_paper_willett_6seeds.csv", None, None),
    ("same_physics_paper_willett_grouped_6seeds", "43a. Study 37e's grouped forces (seed 15485863) judged by the "
     "six seeds", "same_physics_paper_willett_grouped_6seeds.csv", None, None),
    ("same_physics_paper_willett_list_order_s3_6seeds", "43b. Study 38c's grouped forces (seed 198491317) judged by "
     "the six seeds", "same_physics_paper_willett_list_order_s3_6seeds.csv", None, None),
    ("same_physics_paper_willett_touching_first_6seeds", "43c. Study 42c's touching_first (seed 15485863) judged by "
     "the six seeds", "same_physics_paper_willett_touching_first_6seeds.csv", None, None),
    ("same_physics_paper_willett_touching_first_s4", "43d. touching_first on a second packing (seed 217645177) "
     "against LIGGGHTS' order, judged by the six seeds", "same_physics_paper_willett_touching_first_s4.csv", None, None),
    ("build_cost_per_pair_late", "44. Willett over dry per interacting pair late in the shear (paper quarter at "
     "t = 7.6 s, 2 ranks)", "build_cost_per_pair_late_ratios.csv", None, None),
    ("build_cost_per_pair_first_part", "44a. The same for the shear's first 50,000 steps, from rest (paper quarter, "
     "2 ranks)", "build_cost_per_pair_first_part_ratios.csv", None, None),
    ("pair_work_e2e_willett_over_dry", "44b. The pairs of an end-to-end run's output window, part by part (rows "
     "e2e42 and e2e42b)", "pair_work_e2e_willett_over_dry_ratios.csv", None, None),
    ("shear_speed_paper_s44", "44c. Study 37 again, per interacting pair: the paper quarter from rest against "
     "LIGGGHTS' own dry loop", "shear_speed_paper_s44_ratios.csv", None, "shear_speed_paper_s44.png"),
    ("tried_session44", "44d. Tried and not kept: LIGGGHTS' skin 0.5 and 0.6 r_max for Willett (paper quarter, "
     "from rest and at t = 7.6 s, 2 ranks)", "tried_session44.csv", None, None),
    ("same_physics_paper_willett_skin60", "44e. The physics at skin 0.6 r_max: Willett 42 nl end to end against "
     "0.35 r_max on the same packing, judged by the six seeds", "same_physics_paper_willett_skin60.csv", None, None),
]


def fmt(value):
    if isinstance(value, float):
        if value != value:
            return ""
        return "{:.3g}".format(value)
    return str(value)


def table_md(frame, columns):
    if columns:
        frame = frame[[c for c in columns if c in frame.columns]]
    lines = ["| " + " | ".join(frame.columns) + " |", "|" + "---|" * len(frame.columns)]
    for _, row in frame.iterrows():
        lines.append("| " + " | ".join(fmt(v) for v in row.values) + " |")
    return "\n".join(lines)


def main():
    out = ["# Performance: speed against accuracy",
           "",
           "Generated by `bench/make_performance_doc.py` from `bench/results/` (do not edit by hand: edit",
           "`bench/notes/<study>.md` and re-run). Each study states its command, date and machine; every",
           "comparison is measured in one run, on the same grains, as a ratio. Timings on this 2-core VM vary",
           "by up to ~40% between repeats of the same run (see model_cost), so only ratios measured side by",
           "side are reported.",
           ""]
    for study, title, csv, columns, figure in STUDIES:
        out += ["## " + title, ""]
        meta_path = os.path.join(RESULTS, study + ".meta.json")
        csv_path = os.path.join(RESULTS, csv)
        if not os.path.exists(csv_path):
            out += ["Not run yet: `/usr/bin/python3 bench/{}.py`.".format(study), ""]
            continue
        if os.path.exists(meta_path):
            meta = json.load(open(meta_path))
            m = meta["machine"]
            out += ["Run {} ({} s) with `{}` on {} ({} cores, {}, libliggghts3 {}).".format(
                meta["date"], meta["wall_s"], meta["command"], m["cpu"], m["cores"], m["os"], m["libliggghts3"]), ""]
        note = os.path.join(NOTES, study + ".md")
        if os.path.exists(note):
            out += [open(note).read().strip(), ""]
        if figure and os.path.exists(os.path.join(RESULTS, figure)):
            out += ["![{}](../bench/results/{})".format(title, figure), ""]
        frame = pd.read_csv(csv_path)
        if len(frame) > 40:
            out += ["<details><summary>all {} rows ({})</summary>".format(len(frame), csv), ""]
            out += [table_md(frame, columns), "", "</details>", ""]
        else:
            out += [table_md(frame, columns), ""]
    with open(os.path.join(ROOT, "doc", "performance.md"), "w") as f:
        f.write("\n".join(out) + "\n")
    print("wrote doc/performance.md")


if __name__ == "__main__":
    main()
