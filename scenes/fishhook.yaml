# The default scene: the paper's fishhook in its roll-instability case (Zhang, Dong & Du 2008,
# section 4: suspension stiffness x0.6, CG raised to hs 0.4 m above a roll axis lowered to 0.2 m,
# the same SSF 1.25). At 75 km/h and 270 deg the body rolls about 16 deg, the load transfer comes
# within a few per cent of lifting the inner wheels and the RCF falls below zero.
name: fishhook
description: "Paper fishhook, roll-instability case: Ks x0.6, hs 0.4 m, hra 0.2 m, 270 deg, 75 km/h."
vehicle:
  file: vehicles/paper_a1.yaml
  ks_scale: 0.6
  hs: 0.4
  hra: 0.2
tyre: ../assets/tyres/PacejkaBook_Defaults.tir
model:
  type: 9dof
speed_kmh: 75
maneuver:
  type: fishhook
  start_s: 0.5
  amplitude_deg: 270
  rate_degps: 720
  dwell_s: 0.25
  hold_s: 3.0
simulation:
  duration_s: 6.0
  dt_s: 0.001
  output_dt_s: 0.005
render:
  camera: chase
  inset_camera: auto
  size: 1280x720
  fps: 30
