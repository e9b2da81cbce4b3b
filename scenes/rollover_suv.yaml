# Not a paper case: a high-CG sport-utility vehicle in the paper's fishhook (270 deg at 75 km/h,
# NHTSA type 1a as the paper runs it). The numbers are of a mid-size body-on-frame SUV of the
# 1990s: 1.87 t, 1.56 m track, CG 0.78 m above the road (hs 0.58 above a 0.20 m roll axis), so the
# static stability factor is SSF = T / (2 H) = 1.56 / (2 * 0.78) = 1.00 (NHTSA measured SSF 1.0 to
# 1.1 for such vehicles; the paper's car has 1.25). With the total CG (unsprung masses at the
# wheel centres) the rigid vehicle's SSF is 1.05. After the countersteer both left wheels leave
# the road, the roll keeps growing and the total CG passes over the right wheels' contact line:
# rolled_over, where the 9-DOF model stops being valid (docs/rollover.md). The run stops there
# (model.after_rollover: stop); with --set model.after_rollover=tip the roll-plane continuation
# lays the body on its side for the picture.
name: rollover_suv
description: "High-CG SUV (SSF 1.00) in the fishhook 270 deg at 75 km/h: tips over."
vehicle:
  file: vehicles/paper_a1.yaml
  name: suv-high-cg
  ms: 1650          # kg, sprung mass
  mu: 55            # kg, each unsprung mass
  Ixx: 620          # kg m^2
  Iyy: 2300         # kg m^2
  Izz: 2700         # kg m^2
  a: 1.25           # m
  b: 1.45           # m (wheelbase 2.70 m)
  tf: 0.78          # m, half track (track 1.56 m)
  tr: 0.78
  hs: 0.58          # m, CG above the roll axis
  hra: 0.20         # m, roll axis above the road (H = 0.78 m)
  ks: 26000         # N/m per wheel: roll stiffness 4 * 26000 * 0.78^2 = 63 kN m/rad
  cs: 2200          # N s/m per wheel
  body_width: 1.82  # m
  body_height: 1.78 # m
tyre: ../assets/tyres/PacejkaBook_Defaults.tir
model:
  type: 9dof
  after_rollover: stop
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
