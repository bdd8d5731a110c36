dictionary: DICT_4X4_50
table_reference: {id: 49, side: 0.08, table_from_marker: {position: [-0.18513606295482787, 0.7810645495035562, 0], orientation: [0, 0, 0, 1]}}
markers:
  - {id: 0, element: right_hand, side: 0.05, element_from_marker: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}}
  - {id: 1, element: tray, side: 0.06, element_from_marker: {position: [-0.1, 0, 0.02], orientation: [0, 0, 0, 1]}}
