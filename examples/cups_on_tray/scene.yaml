# showme generated demonstration kitchen_cups_on_tray_s01_r1: kitchen task 4, put two cups on a tray, one after the other
# subject 1, repetition 1, seed 1041, noise sigma 0 m, dropout rate 0
# table frame: x to the subject's right, y away, z up from the table top; an object's pose is its box
# centre, so one resting on the table has z = dz / 2
# distractors, never touched: bottle, plate
# pass-by: cup_1 passes bottle at 0.173 m, 0.51 m/s, frame 115
hands: [right_hand]
objects:
  - {name: tray, size: [0.4, 0.3, 0.02]}
  - {name: cup_1, size: [0.08, 0.08, 0.1]}
  - {name: cup_2, size: [0.08, 0.08, 0.1]}
  - {name: bottle, size: [0.07, 0.07, 0.25]}
  - {name: plate, size: [0.22, 0.22, 0.02]}
