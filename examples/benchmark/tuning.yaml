# Demonstrations for tuning baselines and thresholds, kept apart from paper_250.yaml: other
# repetitions (6-7) and other seeds (900000 + ...), 4 per task, 40 in all, so that a method tuned
# here is scored on demonstrations it has never seen.
name: tuning
demonstrations:
  - {task: move_cup, subject: 1, repetition: 6, seed: 901016}
  - {task: move_cup, subject: 3, repetition: 7, seed: 903017}
  - {task: move_cup, subject: 2, repetition: 6, seed: 902016}
  - {task: move_cup, subject: 4, repetition: 7, seed: 904017}
  - {task: move_profile, subject: 6, repetition: 6, seed: 906016}
  - {task: move_profile, subject: 8, repetition: 7, seed: 908017}
  - {task: move_profile, subject: 7, repetition: 6, seed: 907016}
  - {task: move_profile, subject: 9, repetition: 7, seed: 909017}
  - {task: move_tray_with_cups, subject: 2, repetition: 6, seed: 902026}
  - {task: move_tray_with_cups, subject: 4, repetition: 7, seed: 904027}
  - {task: move_tray_with_cups, subject: 3, repetition: 6, seed: 903026}
  - {task: move_tray_with_cups, subject: 5, repetition: 7, seed: 905027}
  - {task: move_assembly, subject: 7, repetition: 6, seed: 907026}
  - {task: move_assembly, subject: 9, repetition: 7, seed: 909027}
  - {task: move_assembly, subject: 8, repetition: 6, seed: 908026}
  - {task: move_assembly, subject: 10, repetition: 7, seed: 910027}
  - {task: toast, subject: 3, repetition: 6, seed: 903036}
  - {task: toast, subject: 5, repetition: 7, seed: 905037}
  - {task: toast, subject: 4, repetition: 6, seed: 904036}
  - {task: toast, subject: 1, repetition: 7, seed: 901037}
  - {task: mark_profile, subject: 8, repetition: 6, seed: 908036}
  - {task: mark_profile, subject: 10, repetition: 7, seed: 910037}
  - {task: mark_profile, subject: 9, repetition: 6, seed: 909036}
  - {task: mark_profile, subject: 6, repetition: 7, seed: 906037}
  - {task: cups_on_tray, subject: 4, repetition: 6, seed: 904046}
  - {task: cups_on_tray, subject: 1, repetition: 7, seed: 901047}
  - {task: cups_on_tray, subject: 5, repetition: 6, seed: 905046}
  - {task: cups_on_tray, subject: 2, repetition: 7, seed: 902047}
  - {task: weigh_and_box, subject: 9, repetition: 6, seed: 909046}
  - {task: weigh_and_box, subject: 6, repetition: 7, seed: 906047}
  - {task: weigh_and_box, subject: 10, repetition: 6, seed: 910046}
  - {task: weigh_and_box, subject: 7, repetition: 7, seed: 907047}
  - {task: clean_cooker, subject: 5, repetition: 6, seed: 905056}
  - {task: clean_cooker, subject: 2, repetition: 7, seed: 902057}
  - {task: clean_cooker, subject: 1, repetition: 6, seed: 901056}
  - {task: clean_cooker, subject: 3, repetition: 7, seed: 903057}
  - {task: polish_stone, subject: 10, repetition: 6, seed: 910056}
  - {task: polish_stone, subject: 7, repetition: 7, seed: 907057}
  - {task: polish_stone, subject: 6, repetition: 6, seed: 906056}
  - {task: polish_stone, subject: 8, repetition: 7, seed: 908057}
