# Thirty demonstrations for checking the path through rendered video and perception
# (`showme eval --through-video`) on layouts video_50.yaml never showed: three subjects of every
# task of paper_250.yaml, each with a repetition video_50 does not use and a seed of its own
# (paper_250's seed times 7 plus 13).
name: video_holdout
demonstrations:
- {task: move_cup, subject: 1, repetition: 3, seed: 7104}
- {task: move_cup, subject: 2, repetition: 4, seed: 14111}
- {task: move_cup, subject: 3, repetition: 5, seed: 21118}
- {task: move_tray_with_cups, subject: 1, repetition: 3, seed: 7174}
- {task: move_tray_with_cups, subject: 2, repetition: 4, seed: 14181}
- {task: move_tray_with_cups, subject: 3, repetition: 5, seed: 21188}
- {task: toast, subject: 1, repetition: 3, seed: 7244}
- {task: toast, subject: 2, repetition: 4, seed: 14251}
- {task: toast, subject: 3, repetition: 5, seed: 21258}
- {task: cups_on_tray, subject: 1, repetition: 3, seed: 7314}
- {task: cups_on_tray, subject: 2, repetition: 4, seed: 14321}
- {task: cups_on_tray, subject: 3, repetition: 5, seed: 21328}
- {task: clean_cooker, subject: 1, repetition: 3, seed: 7384}
- {task: clean_cooker, subject: 2, repetition: 4, seed: 14391}
- {task: clean_cooker, subject: 3, repetition: 5, seed: 21398}
- {task: move_profile, subject: 6, repetition: 3, seed: 42104}
- {task: move_profile, subject: 7, repetition: 4, seed: 49111}
- {task: move_profile, subject: 8, repetition: 5, seed: 56118}
- {task: move_assembly, subject: 6, repetition: 3, seed: 42174}
- {task: move_assembly, subject: 7, repetition: 4, seed: 49181}
- {task: move_assembly, subject: 8, repetition: 5, seed: 56188}
- {task: mark_profile, subject: 6, repetition: 3, seed: 42244}
- {task: mark_profile, subject: 7, repetition: 4, seed: 49251}
- {task: mark_profile, subject: 8, repetition: 5, seed: 56258}
- {task: weigh_and_box, subject: 6, repetition: 3, seed: 42314}
- {task: weigh_and_box, subject: 7, repetition: 4, seed: 49321}
- {task: weigh_and_box, subject: 8, repetition: 5, seed: 56328}
- {task: polish_stone, subject: 6, repetition: 3, seed: 42384}
- {task: polish_stone, subject: 7, repetition: 4, seed: 49391}
- {task: polish_stone, subject: 8, repetition: 5, seed: 56398}
