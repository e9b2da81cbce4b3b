# Not a paper case: the paper's fishhook with the CG raised to an SUV-like height (hs 0.5 m above
# a 0.2 m roll axis: SSF 1.07, normal suspension). After the countersteer both right wheels leave
# the road by more than 50.8 mm (NHTSA two-wheel lift) and land again: a scene that shows wheel
# lift on screen.
name: fishhook_suv
description: "Fishhook 270 deg at 75 km/h with an SUV-like CG height (SSF 1.07): two-wheel lift."
vehicle:
  file: vehicles/paper_a1.yaml
  hs: 0.5
  hra: 0.2
tyre: ../assets/tyres/PacejkaBook_Defaults.tir
model:
  type: 9dof
speed_kmh: 75
maneuver:
  type: fishhook
  start_s: 0.5
  amplitude_deg: 270
simulation:
  duration_s: 6.0
  dt_s: 0.001
  output_dt_s: 0.005
render:
  camera: chase
  inset_camera: auto
