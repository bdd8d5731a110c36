hands: [right_hand]
objects:
  - {name: tray, size: [0.4, 0.3, 0.02]}
  - {name: cup_1, size: [0.08, 0.08, 0.1]}
  - {name: cup_2, size: [0.08, 0.08, 0.1]}
  - {name: bottle, size: [0.07, 0.07, 0.25]}
  - {name: plate, size: [0.22, 0.22, 0.02]}
