# showme marker map: which ArUco marker is on which element. Marker frame as cv::aruco's
# (x right, y up the marker image, z out of the face); side = black square, metres;
# element_from_marker = T_element_marker, orientation as [qx, qy, qz, qw]; an object's frame is
# the centre of its box [dx, dy, dz], x along dx, z up: a marker at the centre of its top face
# is at (0, 0, h/2), h = dz (docs/formats.md).
dictionary: DICT_4X4_50
table_reference: {id: 49, side: 0.08, table_from_marker: {position: [-0.1851, 0.7811, 0], orientation: [0, 0, 0, 1]}}
markers:
  - {id: 0, element: right_hand, side: 0.05, element_from_marker: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}}
  - {id: 1, element: tray, side: 0.06, element_from_marker: {position: [-0.1, 0, 0.01], orientation: [0, 0, 0, 1]}}
  - {id: 2, element: tray, side: 0.06, element_from_marker: {position: [0.1, 0, 0.01], orientation: [0, 0, 0, 1]}}
  - {id: 3, element: cup_1, side: 0.054, element_from_marker: {position: [0, 0, 0.05], orientation: [0, 0, 0, 1]}}
  - {id: 4, element: cup_2, side: 0.054, element_from_marker: {position: [0, 0, 0.05], orientation: [0, 0, 0, 1]}}
  - {id: 5, element: bottle, side: 0.0472, element_from_marker: {position: [0, 0, 0.125], orientation: [0, 0, 0, 1]}}
  - {id: 6, element: plate, side: 0.06, element_from_marker: {position: [-0.055, 0, 0.01], orientation: [0, 0, 0, 1]}}
  - {id: 7, element: plate, side: 0.06, element_from_marker: {position: [0.055, 0, 0.01], orientation: [0, 0, 0, 1]}}
