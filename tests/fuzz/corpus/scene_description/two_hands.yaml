hands: [left_hand, right_hand]
objects: [cup, {name: box, size: [0.1, 0.2, 0.3]}]
