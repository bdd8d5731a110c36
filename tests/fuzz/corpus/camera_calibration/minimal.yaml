%YAML:1.0
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 900., 0., 640., 0., 905., 360., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 4
   cols: 1
   dt: f
   data: [ 0.1, -0.2, 0.001, 0.002 ]
image_width: 1280
image_height: 720
reprojection_error: 0.25
