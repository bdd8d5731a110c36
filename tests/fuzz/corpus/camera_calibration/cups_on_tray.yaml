%YAML:1.0
---
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 900., 0., 6.4250000000000000e+02, 0., 900.,
       3.5750000000000000e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ 5.0000000000000003e-02, -1.0000000000000001e-01,
       1.0000000000000000e-03, 1.0000000000000000e-03, 0. ]
image_width: 1280
image_height: 720
camera_in_table: !!opencv-matrix
   rows: 4
   cols: 4
   dt: d
   data: [ 1., 0., 0., 5.8594819860706360e-01, 0., -1., 0.,
       3.7284346985314315e-01, 0., 0., -1., 1.4174343043417121e+00, 0.,
       0., 0., 1. ]
