dictionary: DICT_4X4_50
markers:
  - {id: 0, element: hand, side: 0.05, element_from_marker: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}}
