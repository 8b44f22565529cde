%YAML:1.0
---
camera_in_flange: !!opencv-matrix
   rows: 4
   cols: 4
   dt: d
   data: [ 9.9763349835505566e-01, -4.6133387981481533e-02,
       -5.0981501284322106e-02, 5.9817262290660587e+01,
       4.3333270736533591e-02, 9.9756055080894712e-01,
       -5.4728193072899174e-02, -7.0022170164804749e+01,
       5.3381931466812881e-02, 5.2389483516258856e-02,
       9.9719893271592119e-01, 4.0215017502084450e+01, 0., 0., 0., 1. ]
method: Horaud
samples: 16
residual_mm: 4.7826342434429064e-01
residual_deg: 4.8869381332560802e-02
reprojection_px: 8.3914887778536437e-02
methods:
   -
      name: Tsai
      residual_mm: 4.7826720025069858e-01
      residual_deg: 4.8869383220822786e-02
      reprojection_px: 8.3912624293559834e-02
   -
      name: Park
      residual_mm: 4.7826903019356198e-01
      residual_deg: 4.8869385459018852e-02
      reprojection_px: 8.3910720136463987e-02
   -
      name: Horaud
      residual_mm: 4.7826342434429064e-01
      residual_deg: 4.8869381332560802e-02
      reprojection_px: 8.3914887778536437e-02
   -
      name: Andreff
      problem: "Rotation normalization issue: determinant(R) is null"
   -
      name: Daniilidis
      residual_mm: 4.7834559724636111e-01
      residual_deg: 4.8871895660544784e-02
      reprojection_px: 8.3006380758762724e-02
